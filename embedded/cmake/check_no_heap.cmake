# Fails when the firmware links an allocator: cmake -DNM=... -DELF=... -P check_no_heap.cmake
execute_process(COMMAND ${NM} ${ELF} OUTPUT_VARIABLE symbols RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "check_no_heap: ${NM} ${ELF} failed")
endif()
foreach(name malloc _malloc_r calloc _calloc_r realloc _realloc_r free _free_r _sbrk _sbrk_r
        _Znwj _Znaj)
  if(symbols MATCHES "[ \n][TtWw] ${name}\n")
    message(FATAL_ERROR "check_no_heap: ${ELF} links ${name}: the firmware must not use a heap")
  endif()
endforeach()
