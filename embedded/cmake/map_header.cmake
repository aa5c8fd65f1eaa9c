# homotopath_fw_map_header(<dir> <target>): a build-time rule that compiles
# maps/random-circles-200.json into <dir>/random_circles_200_map.hpp, for the
# host and the cross build alike, and a <target> to depend on (one target, so
# that parallel builds do not generate the header twice at once).
set(HOMOTOPATH_FW_MAP_JSON ${CMAKE_CURRENT_LIST_DIR}/../../maps/random-circles-200.json)
set(HOMOTOPATH_FW_MAP_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/generate_map_header.cmake)

function(homotopath_fw_map_header dir target)
  set(header ${dir}/random_circles_200_map.hpp)
  add_custom_command(OUTPUT ${header}
    COMMAND ${CMAKE_COMMAND} -DMAP_JSON=${HOMOTOPATH_FW_MAP_JSON} -DOUTPUT=${header}
            -DSYMBOL=kRandomCircles200 -DPLAN_NAME=random_circles_200 -DCAPACITY=200
            -P ${HOMOTOPATH_FW_MAP_SCRIPT}
    DEPENDS ${HOMOTOPATH_FW_MAP_JSON} ${HOMOTOPATH_FW_MAP_SCRIPT}
    COMMENT "Compiling maps/random-circles-200.json into a header"
    VERBATIM)
  add_custom_target(${target} DEPENDS ${header})
endfunction()
