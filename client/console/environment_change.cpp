#include "client/console/environment_change.hpp"

#include "client/console/command_error.hpp"
#include "client/console/session.hpp"

namespace naoxcs::console {

using nlohmann::json;

json ChangeEnvironment(Session& session, EnvironmentRequest request) {
  const msg::ServerStatus status = request.Send(session.link(), session.frames(), session.config());
  if (status.last_change_outcome == msg::ChangeOutcome::kApplied) {
    session.UseLearner([](Learner& learner) { learner.EnvironmentChanged(); });
  }
  session.UpdateView([&](SessionSnapshot& view) {
    request.Record(status, view.environment);
    if (status.last_change_outcome == msg::ChangeOutcome::kApplied) {
      view.Mark("change", request.words);
      view.world_altered = request.change.kind != msg::EnvironmentChangeKind::kScenario;
    }
  });
  return EnvironmentRequest::Answer(status);
}

json ConfirmChange(Session& session) {
  bool waiting = false;
  session.ReadView([&](const SessionSnapshot& view) {
    waiting = view.environment.awaiting_confirmation || view.framework.change_request;
  });
  if (!waiting) throw CommandError(409, "no environment change is waiting to be confirmed");
  session.UseLearner([](Learner& learner) { learner.EnvironmentChanged(); });
  session.UpdateView([](SessionSnapshot& view) {
    const bool operators_change = view.environment.awaiting_confirmation;
    view.environment.awaiting_confirmation = false;
    view.environment.outcome = "confirmed";
    view.Mark("change", operators_change ? "confirmed: " + view.environment.last_request
                                         : "confirmed by the operator");
    // Made by hand: the world may now be anything.
    view.world_altered = true;
  });
  return {{"ok", true}};
}

}  // namespace naoxcs::console
