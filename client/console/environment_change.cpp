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
  session.UpdateView([&](SessionSnapshot& view) { request.Record(status, view.environment); });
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
    view.environment.awaiting_confirmation = false;
    view.environment.outcome = "confirmed";
  });
  return {{"ok", true}};
}

}  // namespace naoxcs::console
