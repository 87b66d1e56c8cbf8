#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace naoxcs::xcs {

/// How the niche GA picks its two parents.
enum class ParentSelection {
  kRouletteWheel,  ///< Probability proportional to fitness (Butz & Wilson 2001).
  kTournament,     ///< Tournament over a fraction tau of the action set (Butz, Sastry & Goldberg
                   ///< 2003).
};

/// How the niche GA recombines the two offspring.
enum class CrossoverKind {
  kUniform,   ///< Each position swaps with probability 1/2.
  kOnePoint,  ///< Swap everything after one random cut.
  kTwoPoint,  ///< Swap between two random cuts (Butz & Wilson 2001).
};

/// How mutation changes a condition position.
enum class MutationKind {
  kNiche,  ///< '#' becomes the input bit, 0/1 becomes '#': the offspring still matches the input.
  kFree,   ///< A position becomes one of the two other symbols at random.
};

/// Which quantity the reinforcement update moves first (equations 1 and 4).
enum class UpdateOrder {
  kPredictionFirst,  ///< Prediction, then the error towards |P - p| with the moved p (Butz &
                     ///< Wilson 2001's algorithmic description; the NAO paper's order (1), (4)).
  kErrorFirst,       ///< Error towards |P - p| with the p before this update, then the prediction
                     ///< (xcspp, XCSF): a rule's first update gives error |P - p_I|, not 0.
};

/// What an offspring's fitness starts from before the reduction offspring_fitness_factor.
enum class OffspringFitness {
  kWhole,     ///< The parent's (macro-classifier) fitness.
  kPerMicro,  ///< The parent's fitness divided by its numerosity: one micro-classifier's share
              ///< (xcspp).
};

/// Every XCS parameter, with the names of Butz & Wilson (2001) and the paper's separate learning
/// rates (equations 1, 4 and 5). The defaults are the `butz-wilson` preset.
///
/// All fields may be changed while the system learns (Xcs::set_parameters); they take effect on the
/// next step. Rewards are assumed to be on the usual 0..1000 scale, which is what epsilon_0 and the
/// initial values are tuned for.
struct Parameters {
  int population_size = 800;         ///< N: the population limit in micro-classifiers.
  double beta_p = 0.2;               ///< beta_p: prediction learning rate (equation 1).
  double beta_eps = 0.2;             ///< beta_eps: prediction error learning rate (equation 4).
  double beta_f = 0.2;               ///< beta_F: fitness learning rate (equation 5).
  double beta_as = 0.2;              ///< Learning rate of the action-set-size estimate.
  double alpha = 0.1;                ///< alpha: accuracy fall-off (equation 6).
  double epsilon_0 = 10.0;           ///< epsilon_0: error below which a classifier is accurate.
  double nu = 5.0;                   ///< nu: accuracy exponent (equation 6).
  double gamma = 0.71;               ///< gamma: discount factor (equation 2).
  double theta_ga = 25.0;            ///< theta_GA: GA threshold on the mean time stamp (eq. 3).
  double chi = 0.8;                  ///< chi: crossover probability.
  double mu = 0.04;                  ///< mu: mutation probability per position and for the action.
  double theta_del = 20.0;           ///< theta_del: experience before the fitness term counts.
  double delta = 0.1;                ///< delta: fraction of the mean fitness below which deletion
                                     ///< votes are raised.
  double theta_sub = 20.0;           ///< theta_sub: experience a subsumer needs.
  double p_hash = 0.33;              ///< P#: probability of '#' per position in covering.
  double prediction_initial = 10.0;  ///< p_I: initial prediction.
  double error_initial = 0.0;        ///< epsilon_I: initial prediction error.
  double fitness_initial = 0.01;     ///< F_I: initial fitness.
  double p_explore = 0.5;            ///< p_explr: exploration probability of the semi-uniform
                                     ///< (epsilon-greedy) selector.
  int theta_mna = 0;              ///< theta_mna: distinct actions [M] must hold; 0 = all actions.
  bool do_ga_subsumption = true;  ///< Offspring subsumed by a parent add to its numerosity.
  bool do_action_set_subsumption = true;  ///< The most general accurate classifier of [A] absorbs
                                          ///< the more specific ones.
  ParentSelection selection = ParentSelection::kRouletteWheel;  ///< Parent selection scheme.
  double tau = 0.4;  ///< Tournament size as a fraction of [A]'s numerosity.
  CrossoverKind crossover = CrossoverKind::kTwoPoint;  ///< Crossover operator.
  MutationKind mutation = MutationKind::kNiche;        ///< Mutation operator.
  double offspring_fitness_factor = 0.1;  ///< Offspring fitness = parents' fitness times this.
  OffspringFitness offspring_fitness = OffspringFitness::kPerMicro;  ///< The fitness it reduces.
  UpdateOrder update_order = UpdateOrder::kErrorFirst;  ///< Order of equations 1 and 4.
  bool ga_subsumption_fallback = false;  ///< When no parent subsumes an offspring, a random
                                         ///< subsumer from the whole population absorbs it
                                         ///< (xcspp); off: the offspring is inserted.
  bool do_specify = false;               ///< Lanzi's Specify operator (XCSS, 1999).
  double specify_probability = 0.5;      ///< P_sp: probability that Specify turns a '#' into the
                                         ///< input bit.
  double specify_experience = 20.0;      ///< N_sp: mean experience [A] needs before Specify acts.

  /// Returns one message per bad field, each naming the field, its value and the allowed range;
  /// empty when every field is valid.
  std::vector<std::string> Problems() const;

  /// Throws std::invalid_argument listing every bad field (see Problems()).
  void Validate() const;

  friend bool operator==(const Parameters&, const Parameters&) = default;
};

/// Sets the field called `key` (the names of ParameterNames(), e.g. "beta_p", "N", "P_hash",
/// "selection") from its text `value`. "beta" sets beta_p, beta_eps, beta_F and beta_as at once.
/// Throws std::invalid_argument naming the key for an unknown key or an unparsable value; the
/// range is checked by Validate(), not here.
void SetParameter(Parameters& parameters, std::string_view key, std::string_view value);

/// Returns every field as (key, text value) pairs in a fixed order; SetParameter() reads them back
/// exactly (doubles are written with 17 significant digits).
std::vector<std::pair<std::string, std::string>> ParameterValues(const Parameters& parameters);

/// Returns the keys SetParameter() accepts, in the order of ParameterValues().
std::vector<std::string> ParameterNames();

/// Returns the named preset: "butz-wilson" (the Butz & Wilson 2001 defaults, with the update order,
/// offspring fitness and subsumption fallback chosen by docs/xcs-validation.md), "wilson-woods2"
/// (Wilson 1995's Woods2 settings), "nao-paper" (Table I of the NAO paper exactly, equations 1 and
/// 4 in the paper's order, the rest from wilson-woods2), "mux20" (butz-wilson with N = 2000,
/// P# = 0.5, uniform crossover, theta_GA = 12 and mu = 0.02: the 20-multiplexer at >= 99 % after a
/// median 23 000 explore problems against butz-wilson's 42 500 on seeds 11-40,
/// docs/xcs-validation.md) or "mux37" (butz-wilson with the larger P# and tournament selection
/// that learn the 37-multiplexer). Throws std::invalid_argument listing the known names for any
/// other name.
Parameters Preset(std::string_view name);

/// Returns the defaults for multi-step problems (mazes): `butz-wilson` without action-set
/// subsumption (it over-generalises in aliased mazes: Maze4 stalls at 6-10 steps with it), with
/// Specify (it keeps Maze6 from over-generalising into a loop) and with mutation mu = 0.01
/// (Wilson 1995's Woods2 value; with 0.04 Maze5 stays 0.4 step above the optimum,
/// docs/xcs-validation.md). N is the caller's to size for the maze.
Parameters MultiStepDefaults();

/// Returns the names Preset() accepts.
std::vector<std::string> PresetNames();

}  // namespace naoxcs::xcs
