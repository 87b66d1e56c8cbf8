#include "client/xcs/xcs.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>

#include "client/xcs/covering.hpp"
#include "client/xcs/deletion.hpp"
#include "client/xcs/genetic_algorithm.hpp"
#include "client/xcs/serialization.hpp"
#include "client/xcs/specify.hpp"
#include "client/xcs/subsumption.hpp"
#include "client/xcs/update.hpp"
#include "common/atomic_file.hpp"

namespace naoxcs::xcs {

namespace {

void CheckShape(const Parameters& parameters, int action_count) {
  parameters.Validate();
  if (parameters.theta_mna > action_count) {
    throw std::invalid_argument("theta_mna = " + std::to_string(parameters.theta_mna) +
                                " exceeds the " + std::to_string(action_count) + " actions");
  }
  const int needed = parameters.theta_mna == 0 ? action_count : parameters.theta_mna;
  if (parameters.population_size < needed) {
    throw std::invalid_argument("N = " + std::to_string(parameters.population_size) +
                                " cannot hold the " + std::to_string(needed) +
                                " covering classifiers one input needs");
  }
}

}  // namespace

Xcs::Xcs(const Parameters& parameters, std::size_t input_length, int action_count,
         std::uint64_t seed)
    : parameters_(parameters),
      action_count_(action_count),
      random_(seed),
      population_(input_length),
      prediction_array_(action_count > 0 ? action_count : 0),
      input_(input_length),
      previous_input_(input_length),
      action_present_(static_cast<std::size_t>(action_count > 0 ? action_count : 0), 0) {
  if (input_length == 0) {
    throw std::invalid_argument("XCS input length must be at least 1 bit");
  }
  if (action_count < 1) {
    throw std::invalid_argument("XCS needs at least 1 action, got " + std::to_string(action_count));
  }
  CheckShape(parameters, action_count);
}

std::array<IndexSet*, 3> Xcs::Tracked() {
  return {&match_set_.mutable_indices(), &action_set_.mutable_indices(),
          &previous_action_set_.mutable_indices()};
}

const MatchSet& Xcs::FormMatchSet(const BitString& input) {
  if (input.size() != input_length()) {
    throw std::invalid_argument("input has " + std::to_string(input.size()) +
                                " bits, this XCS expects " + std::to_string(input_length()));
  }
  input_ = input;
  action_set_.Clear();
  match_set_.Form(population_, input_);
  if (mode_ != LearningMode::kFrozen) {
    Cover(input_);
  }
  prediction_array_.Form(population_, match_set_.indices());
  have_match_set_ = true;
  return match_set_;
}

void Xcs::Cover(const BitString& input) {
  const int needed = parameters_.theta_mna == 0 ? action_count_ : parameters_.theta_mna;
  // Deletion may remove a classifier just created; a bounded number of rounds keeps a pathological
  // setting from looping forever (N >= theta_mna is checked, so this practically never binds).
  for (int round = 0; round < 64; ++round) {
    std::fill(action_present_.begin(), action_present_.end(), 0);
    int distinct = 0;
    for (std::uint32_t index : match_set_.indices()) {
      auto& present = action_present_[static_cast<std::size_t>(population_[index].action)];
      distinct += present == 0 ? 1 : 0;
      present = 1;
    }
    if (distinct >= needed) {
      return;
    }
    while (distinct < needed) {
      const auto missing =
          static_cast<int>(random_.Below(static_cast<std::uint64_t>(action_count_ - distinct)));
      int action = 0;
      for (int seen = -1; action < action_count_; ++action) {
        if (action_present_[static_cast<std::size_t>(action)] == 0 && ++seen == missing) {
          break;
        }
      }
      action_present_[static_cast<std::size_t>(action)] = 1;
      ++distinct;
      const std::uint32_t index =
          population_.Add(MakeCoveringClassifier(input, action, parameters_, time_step_, random_));
      match_set_.mutable_indices().push_back(index);
      ++covering_count_;
    }
    DeleteWhileOverLimit();
  }
}

int Xcs::SelectAction(const ActionSelector& selector) {
  if (!have_match_set_) {
    throw std::logic_error("SelectAction needs a match set: call FormMatchSet first");
  }
  const int action = selector(prediction_array_, random_);
  if (action < 0 || action >= action_count_) {
    throw std::logic_error("action selector returned " + std::to_string(action) + ", outside [0, " +
                           std::to_string(action_count_) + ")");
  }
  return action;
}

const ActionSet& Xcs::FormActionSet(int action) {
  if (action < 0 || action >= action_count_) {
    throw std::invalid_argument("action " + std::to_string(action) + " is outside [0, " +
                                std::to_string(action_count_) + ")");
  }
  if (!have_match_set_) {
    throw std::logic_error("FormActionSet needs a match set: call FormMatchSet first");
  }
  action_set_.Form(population_, match_set_, action);
  return action_set_;
}

SetMatch Xcs::ActionSetMatch(const BitString& input) const {
  return action_set_.MatchAgainst(population_, input);
}

std::size_t Xcs::RestrictActionSet(const BitString& input) {
  return action_set_.Restrict(population_, input);
}

SetMatch Xcs::PreviousActionSetMatch(const BitString& input) const {
  return previous_action_set_.MatchAgainst(population_, input);
}

std::size_t Xcs::RestrictPreviousActionSet(const BitString& input) {
  return previous_action_set_.Restrict(population_, input);
}

void Xcs::Reward(double reward, bool end_of_problem) {
  if (action_set_.action() < 0) {
    throw std::logic_error("Reward needs an action set: call FormActionSet first");
  }
  if (mode_ != LearningMode::kFrozen) {
    if (!previous_action_set_.empty()) {
      const double payoff = previous_reward_ + parameters_.gamma * prediction_array_.Max();
      UpdateAndDiscover(previous_action_set_, payoff, previous_input_);
    }
    if (end_of_problem && !action_set_.empty()) {
      UpdateAndDiscover(action_set_, reward, input_);
    }
  }
  if (end_of_problem) {
    previous_action_set_.Clear();
  } else {
    previous_action_set_ = action_set_;
    previous_input_ = input_;
    previous_reward_ = reward;
  }
  action_set_.Clear();
  have_match_set_ = false;
  if (mode_ == LearningMode::kLearn) {
    ++time_step_;
  }
}

void Xcs::UpdateAndDiscover(ActionSet& set, double payoff, const BitString& input) {
  UpdateSet(population_, set.indices(), payoff, parameters_);
  if (mode_ != LearningMode::kLearn) {
    return;
  }
  const auto tracked = Tracked();
  if (parameters_.do_action_set_subsumption) {
    DoActionSetSubsumption(population_, set.indices(), parameters_, tracked);
  }
  if (parameters_.do_specify && !set.empty() &&
      ShouldSpecify(population_, set.indices(), parameters_)) {
    ApplySpecify(population_, set.indices(), input, time_step_, parameters_, random_, tracked);
  }
  if (!set.empty() && ShouldRunGa(population_, set.indices(), time_step_, parameters_)) {
    ++ga_count_;
    RunGa(population_, set.indices(), input, action_count_, time_step_, parameters_, random_,
          tracked);
  }
}

void Xcs::EndProblem() {
  match_set_.Clear();
  action_set_.Clear();
  previous_action_set_.Clear();
  previous_reward_ = 0;
  have_match_set_ = false;
}

void Xcs::DeleteWhileOverLimit() {
  DeleteToLimit(population_, parameters_, random_, Tracked());
}

void Xcs::set_parameters(const Parameters& parameters) {
  CheckShape(parameters, action_count_);
  parameters_ = parameters;
  DeleteWhileOverLimit();
}

void Xcs::RestorePopulation(Population population, std::int64_t time_step) {
  if (population.condition_length() != input_length()) {
    throw std::invalid_argument("population conditions have " +
                                std::to_string(population.condition_length()) +
                                " positions, this XCS expects " + std::to_string(input_length()));
  }
  for (std::size_t i = 0; i < population.size(); ++i) {
    const int action = population[i].action;
    if (action < 0 || action >= action_count_) {
      throw std::invalid_argument("classifier " + std::to_string(i) + " has action " +
                                  std::to_string(action) + ", outside [0, " +
                                  std::to_string(action_count_) + ")");
    }
  }
  if (population.micro_size() > parameters_.population_size) {
    throw std::invalid_argument(
        "population holds " + std::to_string(population.micro_size()) +
        " micro-classifiers, more than N = " + std::to_string(parameters_.population_size));
  }
  population_ = std::move(population);
  time_step_ = time_step;
  EndProblem();
}

void Xcs::Save(std::ostream& out) const {
  WriteXcs(out, *this);
}

void Xcs::Save(const std::filesystem::path& path) const {
  std::ostringstream text;
  WriteXcs(text, *this);
  WriteFileAtomically(path, text.str());
}

Xcs Xcs::Load(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw std::runtime_error("cannot open " + path.string());
  }
  return ReadXcs(in, path.string());
}

Xcs Xcs::Load(std::istream& in, const std::string& source) {
  return ReadXcs(in, source);
}

}  // namespace naoxcs::xcs
