// Internal: the seam between plan()'s entry point (planner.cpp) and the two ways of
// tracing a curve, paper mode (paper_mode.cpp) and auto mode (auto_mode/).
//
// The entry point validates the problem, moves it into its frame (map_frame.hpp),
// builds the obstacle models and the normalisation, and hands a strategy a
// PlanContext. The strategy traces and writes the curve into a PlanResult; the entry
// point then maps the result back to the world and runs the exact check on it.
#pragma once

#include <vector>

#include "homotopath/map_frame.hpp"
#include "homotopath/path_check.hpp"
#include "homotopath/planner.hpp"
#include "planner/deadline.hpp"

namespace homotopath::detail {

/// A problem in the frame it is planned in (map_frame.hpp), with the world it came from
/// and the parameters, all validated: its map and parameters by validate_map(), its start
/// and goal by validate_query_values() (whose box gave the frame) and, in the constructor,
/// by validate_query(). A ValidatedQuery holds a problem validate() accepts.
class ValidatedQuery {
 public:
  /// `moved`: the problem in `frame`, or anything for the identity frame (then `world`
  /// is the problem in the frame). `obstacles`: as validate_query() takes them. Throws
  /// InvalidInput as validate_query() does.
  ValidatedQuery(const Problem& world, const PlannerParameters& parameters, const MapFrame& frame,
                 Problem moved, const std::vector<PreparedObstacle>* obstacles);

  const Problem& world() const { return world_; }
  const Problem& framed() const { return frame_.identity ? world_ : moved_; }
  const PlannerParameters& parameters() const { return parameters_; }
  const MapFrame& frame() const { return frame_; }

 private:
  const Problem& world_;
  const PlannerParameters& parameters_;
  MapFrame frame_;
  Problem moved_;
};

/// What a strategy is given: a validated query in its frame with all its models. Everything
/// is read-only and outlives the call.
struct PlanContext {
  PlanContext(const ValidatedQuery& query, const PlanOptions& plan_options,
              const Deadline& plan_deadline, const std::vector<ModelObstacle>& models,
              const Normalisation& query_normalisation, double protrusion)
      : problem(query.framed()),
        parameters(query.parameters()),
        options(plan_options),
        deadline(plan_deadline),
        model(models),
        normalisation(query_normalisation),
        model_protrusion(protrusion) {}

  const Problem& problem;               ///< validated, in the plan's frame
  const PlannerParameters& parameters;  ///< validated with the problem
  const PlanOptions& options;
  const Deadline& deadline;                 ///< the whole plan's budget
  const std::vector<ModelObstacle>& model;  ///< obstacle_models(problem, parameters), all
  const Normalisation& normalisation;       ///< normalisation_for(problem)
  /// Auto mode: model_protrusion(problem, model); 0 in paper mode, which has no use for it.
  double model_protrusion;
};

/// The strategies. Each writes the result's path (in the frame, start .. goal when it
/// reaches the goal), lambda, reason, detail and stats (adding its phases to
/// stats.phases); auto mode also attempts, legs and, with no_path_exists, the barrier.
/// Neither touches the result's model, normalisation or parameters (the context refers
/// to the first two), nor checks the path.
void plan_paper_mode(const PlanContext& context, PlanResult& result);
void plan_auto_mode(const PlanContext& context, PlanResult& result);

}  // namespace homotopath::detail
