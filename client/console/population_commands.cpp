#include "client/console/population_commands.hpp"

#include "client/console/session.hpp"

namespace naoxcs::console {

using nlohmann::json;

json SavePopulation(Session& session, const std::string& name, bool overwrite) {
  const PopulationStore& store = session.store();
  const std::filesystem::path path = store.PathFor(name);
  std::string text;
  std::size_t classifiers = 0;
  session.UseLearner([&](Learner& learner) {
    text = PopulationStore::Serialize(learner);
    classifiers = learner.Population().size();
  });
  store.Save(path, overwrite, text);
  session.UpdateView([&](SessionSnapshot& view) { view.last_saved = path.filename().string(); });
  return PopulationStore::Answer(path, classifiers);
}

json LoadPopulation(Session& session, const std::string& name) {
  const PopulationStore& store = session.store();
  const std::filesystem::path path = store.PathFor(name);
  session.RequireNotRunning("loading a population");
  store.CheckExists(path);
  std::size_t classifiers = 0;
  session.UseLearner(
      [&](Learner& learner) {
        PopulationStore::LoadInto(learner, path);
        classifiers = learner.Population().size();
      },
      true);
  session.UpdateView([&](SessionSnapshot& view) { view.last_loaded = path.filename().string(); });
  return PopulationStore::Answer(path, classifiers);
}

}  // namespace naoxcs::console
