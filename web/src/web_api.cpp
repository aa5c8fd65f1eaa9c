#include "web_api.hpp"

#include <chrono>
#include <exception>
#include <new>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "homotopath/io/map_file.hpp"
#include "homotopath/path_check.hpp"
#include "homotopath/planner.hpp"

namespace {

using Json = nlohmann::json;
using homotopath::ModelObstacle;
using homotopath::PlanResult;

// The answer of the last call: the caller reads it before calling again.
std::string g_answer;

Json model_json(const std::vector<ModelObstacle>& model) {
  Json items = Json::array();
  for (const ModelObstacle& m : model) {
    Json item = {{"type", homotopath::to_string(m.shape)},
                 {"center", {m.center.x, m.center.y}},
                 {"angle_deg", m.angle_deg},
                 {"repulsion", m.repulsion}};
    if (m.shape == homotopath::ObstacleShape::circle) {
      item["radius"] = m.radius;
    } else {
      item["alpha"] = m.alpha;
      item["beta"] = m.beta;
      item["eta"] = m.eta;
    }
    items.push_back(std::move(item));
  }
  return items;
}

bool same_points(const std::vector<homotopath::Vec2d>& a, const std::vector<homotopath::Vec2d>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].x != b[i].x || a[i].y != b[i].y) return false;
  return true;
}

// The fields of the result file (homotopath plan -o, io::result_to_json()) that the page
// shows, written by nlohmann's dump(): result_to_json()'s line-wrapping writer costs
// several times the plan itself in WebAssembly. Numbers are written to round-trip
// exactly, non-finite ones as null (min_clearance without obstacles), as in the file.
Json result_json(const PlanResult& result) {
  Json path = Json::array();
  for (const homotopath::Vec2d& p : result.path) path.push_back({p.x, p.y});
  Json attempts = Json::array();
  for (const homotopath::PlanAttempt& attempt : result.attempts)
    attempts.push_back({{"what", attempt.what},
                        {"reason", homotopath::to_string(attempt.reason)},
                        {"steps", attempt.steps},
                        {"time_ms", attempt.time_ms}});
  Json phases = Json::array();
  for (const homotopath::PhaseTime& phase : result.stats.phases)
    phases.push_back({{"phase", phase.phase}, {"ms", phase.ms}});
  return {{"status", result.success() ? "success" : "failed"},
          {"reason", homotopath::to_string(result.reason)},
          {"detail", result.detail},
          {"path", std::move(path)},
          {"lambda", result.lambda},
          {"length", result.length},
          {"min_clearance", result.min_clearance},
          {"stats",
           {{"steps", result.stats.steps},
            {"newton_iterations", result.stats.newton_iterations},
            {"reversals", result.stats.reversals},
            {"rotations", result.stats.rotations},
            {"time_ms", result.stats.time_ms},
            {"legs", result.legs},
            {"phases", std::move(phases)}}},
          {"attempts", std::move(attempts)},
          {"parameters",
           {{"mode", homotopath::to_string(result.parameters.mode)},
            {"eta", result.parameters.resolved_eta()}}}};
}

std::vector<std::string> read_overrides(const char* overrides_json) {
  std::vector<std::string> overrides;
  if (overrides_json == nullptr || *overrides_json == '\0') return overrides;
  const Json list = Json::parse(overrides_json);
  if (list.is_null()) return overrides;
  if (!list.is_array()) throw std::invalid_argument("overrides: expected an array of strings");
  for (const Json& item : list) {
    if (!item.is_string()) throw std::invalid_argument("overrides: expected \"key=value\" strings");
    overrides.push_back(item.get<std::string>());
  }
  return overrides;
}

std::string plan_answer(const char* map_json, const char* source, const char* overrides_json,
                        int repeat) {
  const std::string name = source != nullptr && *source != '\0' ? source : "<map>";
  const homotopath::io::MapFile map = homotopath::io::parse_map(
      map_json != nullptr ? map_json : "", name, read_overrides(overrides_json));
  homotopath::PlanOptions options;
  options.time_limit_s = 1;  // the CLI's default budget

  PlanResult result;
  Json runs_ms = Json::array(), wall_ms = Json::array();
  bool same_path = true;
  for (int run = 0; run < (repeat < 1 ? 1 : repeat); ++run) {
    const auto begin = std::chrono::steady_clock::now();
    PlanResult this_run = homotopath::plan(map.problem, map.parameters, options);
    const std::chrono::duration<double, std::milli> wall = std::chrono::steady_clock::now() - begin;
    runs_ms.push_back(this_run.stats.time_ms);
    wall_ms.push_back(wall.count());
    if (run == 0)
      result = std::move(this_run);
    else
      same_path = same_path && same_points(this_run.path, result.path);
  }
  const homotopath::PathCheck check = homotopath::check_path(map.problem, result.path);

  Json answer = {{"ok", true},
                 {"result", result_json(result)},
                 {"model", model_json(result.model)},
                 {"verified", result.success() && check.ok},
                 {"check", check.message},
                 {"runs_ms", std::move(runs_ms)},
                 {"wall_ms", std::move(wall_ms)},
                 {"same_path", same_path}};
  return answer.dump();
}

std::string error_answer(const std::string& message) {
  return Json{{"ok", false}, {"error", message}}.dump();
}

}  // namespace

extern "C" const char* hp_plan(const char* map_json, const char* source, const char* overrides_json,
                               int repeat) {
  try {
    g_answer = plan_answer(map_json, source, overrides_json, repeat);
  } catch (const homotopath::io::MapError& e) {
    g_answer = error_answer(e.what());
  } catch (const homotopath::InvalidInput& e) {
    g_answer = error_answer(e.what());
  } catch (const nlohmann::json::exception& e) {
    g_answer = error_answer(std::string("overrides: ") + e.what());
  } catch (const std::bad_alloc&) {
    g_answer = error_answer("out of memory");
  } catch (const std::exception& e) {
    g_answer = error_answer(e.what());
  }
  return g_answer.c_str();
}

extern "C" const char* hp_build_info() {
#if defined(__EMSCRIPTEN__) && defined(__wasm_simd128__)
  return "wasm32 simd128";
#elif defined(__EMSCRIPTEN__)
  return "wasm32";
#else
  return "native";
#endif
}
