// The page's whole interface to the planner: JSON text in, JSON text out, so that the
// WebAssembly module needs no binding library and the same function runs natively for
// the speed comparison (native_bench.cpp).
#pragma once

extern "C" {

/// Plans the map `map_json` (the map file format, README "Map file") with the planner
/// overrides `overrides_json` (a JSON array of "key=value" strings, as the CLI's --set
/// takes them; "" or null for none), `repeat` times (at least once), and returns
///   {"ok": true, "result": the result file's fields (homotopath plan -o: status,
///    reason, detail, path, lambda, length, min_clearance, stats, attempts) with
///    stats.phases and parameters.mode, "model": the obstacle models (PlanResult::model,
///    world units), "verified": the path passed check_path(), "check": its message,
///    "runs_ms": PlanStats::time_ms of each run, "wall_ms": the wall time of each plan()
///    call, "same_path": every run gave the path of the first, bit for bit}
/// or {"ok": false, "error": "<source>: field: message"} for a bad map or override.
/// `source` names the map in messages. The text stays valid until the next call.
const char* hp_plan(const char* map_json, const char* source, const char* overrides_json,
                    int repeat);

/// The library's version and how this module was built ("wasm simd128", "native").
const char* hp_build_info();
}
