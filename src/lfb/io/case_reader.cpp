#include "lfb/io/case_reader.hpp"

#include <toml++/toml.h>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>
#include <utility>
#include <vector>

#include "lfb/contact/hertz_mindlin.hpp"
#include "lfb/contact/linear_spring_dashpot.hpp"
#include "lfb/contact/wet_restitution.hpp"
#include "lfb/core/error.hpp"
#include "lfb/fluid/liquid_model.hpp"
#include "lfb/fluid/voidage_model.hpp"
#include "lfb/geometry/axial_cells.hpp"

namespace lfb {

namespace {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
    row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string did_you_mean(std::string_view key, const std::vector<std::string>& known) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(3, key.size() / 3) + 1;
  for (const auto& k : known) {
    // A word cut short ("hertz" for "hertz_mindlin") is as good as a near miss.
    if (key.size() >= 3 && k.rfind(key, 0) == 0) return " (did you mean '" + k + "'?)";
    const std::size_t d = edit_distance(key, k);
    if (d < best_d) best_d = d, best = k;
  }
  return best.empty() ? "" : " (did you mean '" + best + "'?)";
}

std::string fmt_num(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

constexpr double kInf = std::numeric_limits<double>::infinity();

// Osmium, the densest element: 22.59 g/cm^3 (CRC Handbook of Chemistry and Physics).
constexpr double kDensestSolid = 22590.0;

constexpr std::string_view kTerminalVelocityRule =
    "must be \"auto\" (no calibration: the drag closure's own free-fall v_t for these particles "
    "and this liquid) or a speed > 0";

struct Range {
  double lo = -kInf, hi = kInf;
  bool lo_open = false, hi_open = false;
  bool contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  std::string describe() const {
    std::string s;
    if (std::isfinite(lo)) s += (lo_open ? "> " : ">= ") + fmt_num(lo);
    if (std::isfinite(hi))
      s += (s.empty() ? "" : " and ") + std::string(hi_open ? "< " : "<= ") + fmt_num(hi);
    return s;
  }
};
constexpr Range kPositive{0.0, kInf, true, false};
constexpr Range kNonNegative{0.0, kInf, false, false};

/// Reads one table, remembering which keys were read, so that leftovers can be reported.
class Section {
 public:
  Section(const toml::table* t, std::string prefix, const std::string& source)
      : table_(t), prefix_(std::move(prefix)), source_(source) {}

  double number(const std::string& key, double fallback, Range range) {
    known_.push_back(key);
    const toml::node* n = find(key);
    if (!n) return fallback;
    return number_value(key, *n, range);
  }
  /// A number, or the string "auto" (returned empty: the value follows from the case's materials).
  std::optional<double> number_or_auto(const std::string& key, std::optional<double> fallback,
                                       Range range) {
    known_.push_back(key);
    const toml::node* n = find(key);
    if (!n) return fallback;
    if (auto s = n->value_exact<std::string>()) {
      if (*s != "auto")
        fail(key, "must be \"auto\" or a number, got '" + *s + "'" + did_you_mean(*s, {"auto"}));
      return std::nullopt;
    }
    if (!n->is_number()) fail(key, "must be \"auto\" or a number, got " + type_name(*n));
    return number_value(key, *n, range);
  }
  std::uint64_t integer(const std::string& key, std::uint64_t fallback, std::uint64_t lo,
                        std::uint64_t hi) {
    known_.push_back(key);
    const toml::node* n = find(key);
    if (!n) return fallback;
    auto i = n->value_exact<std::int64_t>();
    if (!i) fail(key, "must be an integer, got " + type_name(*n));
    if (*i < 0 || static_cast<std::uint64_t>(*i) < lo || static_cast<std::uint64_t>(*i) > hi)
      fail(key, "must be between " + std::to_string(lo) + " and " + std::to_string(hi) + ", got " +
                    std::to_string(*i));
    return static_cast<std::uint64_t>(*i);
  }
  bool boolean(const std::string& key, bool fallback) {
    known_.push_back(key);
    const toml::node* n = find(key);
    if (!n) return fallback;
    auto b = n->value_exact<bool>();
    if (!b) fail(key, "must be true or false, got " + type_name(*n));
    return *b;
  }
  std::string choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& choices) {
    known_.push_back(key);
    const toml::node* n = find(key);
    if (!n) return fallback;
    auto s = n->value_exact<std::string>();
    if (!s) fail(key, "must be a string, got " + type_name(*n));
    if (!choices.empty() && std::find(choices.begin(), choices.end(), *s) == choices.end()) {
      std::string list;
      for (const auto& c : choices)
        list += (list.empty() ? "'" : ", '") + c + "'";
      fail(key, "must be one of " + list + ", got '" + *s + "'" + did_you_mean(*s, choices));
    }
    return *s;
  }
  /// Marks keys as known without reading them (the sub-tables of the top level).
  void allow(const std::vector<std::string>& keys) {
    known_.insert(known_.end(), keys.begin(), keys.end());
  }
  /// Rejects every key of the table that was not read.
  void finish() const {
    if (!table_) return;
    for (const auto& [k, v] : *table_) {
      const std::string key(k.str());
      if (std::find(known_.begin(), known_.end(), key) == known_.end())
        throw InputError(source_ + ": " + prefix_ + key, "unknown key" + did_you_mean(key, known_));
    }
  }
  [[noreturn]] void fail(const std::string& key, const std::string& why) const {
    throw InputError(source_ + ": " + prefix_ + key, why);
  }

 private:
  double number_value(const std::string& key, const toml::node& n, Range range) const {
    double v = 0.0;
    if (auto f = n.value_exact<double>())
      v = *f;
    else if (auto i = n.value_exact<std::int64_t>())
      v = static_cast<double>(*i);
    else
      fail(key, "must be a number, got " + type_name(n));
    if (!std::isfinite(v)) fail(key, "must be finite");
    if (!range.contains(v)) fail(key, "must be " + range.describe() + ", got " + fmt_num(v));
    return v;
  }
  const toml::node* find(const std::string& key) const {
    return table_ ? table_->get(key) : nullptr;
  }
  static std::string type_name(const toml::node& n) {
    std::ostringstream s;
    s << n.type();
    return s.str();
  }
  const toml::table* table_;
  std::string prefix_;
  const std::string& source_;
  std::vector<std::string> known_;
};

/// A string key with a fixed set of values, each naming one enumerator.
template <class E>
E pick(Section& s, const std::string& key, E fallback,
       const std::vector<std::pair<std::string, E>>& names) {
  std::vector<std::string> words;
  std::string current;
  for (const auto& [w, e] : names) {
    words.push_back(w);
    if (e == fallback) current = w;
  }
  const std::string chosen = s.choice(key, current, words);
  for (const auto& [w, e] : names)
    if (w == chosen) return e;
  return fallback;
}

template <class E>
std::string name_of(E value, const std::vector<std::pair<std::string, E>>& names) {
  for (const auto& [w, e] : names)
    if (e == value) return w;
  return "";
}

const std::vector<std::pair<std::string, DragClosure>> kDragClosures = {
    {"di_felice", DragClosure::di_felice},
    {"wen_yu", DragClosure::wen_yu},
    {"beetstra", DragClosure::beetstra},
    {"tang", DragClosure::tang}};
const std::vector<std::pair<std::string, DragCoefficientUpdate>> kDragUpdates = {
    {"every_step", DragCoefficientUpdate::every_step},
    {"interval", DragCoefficientUpdate::interval}};
const std::vector<std::pair<std::string, BuoyancyDragFormulation>> kFormulations = {
    {"consistent", BuoyancyDragFormulation::consistent},
    {"paper_literal", BuoyancyDragFormulation::paper_literal},
    {"pressure_gradient", BuoyancyDragFormulation::pressure_gradient}};
const std::vector<std::pair<std::string, AddedMass>> kAddedMasses = {{"none", AddedMass::none},
                                                                     {"zuber", AddedMass::zuber}};
const std::vector<std::pair<std::string, PressureShareSlip>> kPressureShareSlips = {
    {"whole", PressureShareSlip::whole}, {"mean", PressureShareSlip::mean}};
const std::vector<std::pair<std::string, FluctuationProcess>> kFluctuations = {
    {"ornstein_uhlenbeck", FluctuationProcess::ornstein_uhlenbeck},
    {"redraw", FluctuationProcess::redraw},
    {"off", FluctuationProcess::off}};
const std::vector<std::pair<std::string, RadialDistribution>> kRadialDistributions = {
    {"bagnold", RadialDistribution::bagnold},
    {"carnahan_starling", RadialDistribution::carnahan_starling},
    {"lun_savage", RadialDistribution::lun_savage}};
const std::vector<std::pair<std::string, MeanLiquidVelocity>> kMeanVelocities = {
    {"interstitial", MeanLiquidVelocity::interstitial},
    {"volume_flux", MeanLiquidVelocity::volume_flux}};
const std::vector<std::pair<std::string, ElasticForceChoice>> kElasticForces = {
    {"foscolo_gibilaro", ElasticForceChoice::foscolo_gibilaro}, {"off", ElasticForceChoice::off}};
const std::vector<std::pair<std::string, VoidageChoice>> kVoidages = {
    {"own_cell", VoidageChoice::own_cell},
    {"axial_kernel", VoidageChoice::axial_kernel},
    {"particle_kernel", VoidageChoice::particle_kernel},
    {"ring_cells", VoidageChoice::ring_cells}};
const std::vector<std::pair<std::string, RingFlux>> kRingFluxes = {
    {"even", RingFlux::even}, {"equal_pressure_gradient", RingFlux::equal_pressure_gradient}};
const std::vector<std::pair<std::string, DurisDenominator>> kDurisDenominators = {
    {"terminal_velocity", DurisDenominator::terminal_velocity},
    {"superficial_velocity", DurisDenominator::superficial_velocity}};
const std::vector<std::pair<std::string, AnisotropyReading>> kAnisotropies = {
    {"three_dimensional_total", AnisotropyReading::three_dimensional_total},
    {"radial_plus_axial", AnisotropyReading::radial_plus_axial}};

void apply_override(toml::table& root, const std::string& assignment, const std::string& source) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set " + assignment, "expected section.key=value");
  const std::string path = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    // Bare words are taken as strings: --set contact.law=hertz_mindlin
    try {
      parsed = toml::parse("v = \"" + value + "\"");
    } catch (const toml::parse_error& e) {
      throw InputError("--set " + path, "cannot read the value '" + value + "'");
    }
  }
  toml::table* t = &root;
  std::string rest = path;
  for (auto dot = rest.find('.'); dot != std::string::npos; dot = rest.find('.')) {
    const std::string part = rest.substr(0, dot);
    rest = rest.substr(dot + 1);
    auto* node = t->get(part);
    if (!node) node = &t->insert_or_assign(part, toml::table{}).first->second;
    t = node->as_table();
    if (!t)
      throw InputError(source + ": " + part, "--set " + path + ": '" + part + "' is not a table");
  }
  t->insert_or_assign(rest, *parsed.get("v"));
}

const toml::table* sub(const toml::table& root, const std::string& name,
                       const std::string& source) {
  const toml::node* n = root.get(name);
  if (!n) return nullptr;
  if (!n->is_table()) throw InputError(source + ": " + name, "must be a table ([" + name + "])");
  return n->as_table();
}

/// The values to_toml writes for the keys that may be "auto": a number as given, or "auto" with
/// a comment holding the value the run derives from it (when the liquid is on and valid).
struct ResolvedLiquidKeys {
  std::string terminal_velocity, minimum_fluidization_velocity;
};

ResolvedLiquidKeys resolved_liquid_keys(const Case& c) {
  const auto& l = c.liquid;
  std::optional<LiquidConstants> k;
  if (l.enabled && c.particles.density_kg_m3 > l.density_kg_m3 && c.gravity.acceleration_m_s2 > 0.0)
    k = liquid_constants(l, c.particles.diameter_m, c.particles.density_kg_m3,
                         c.gravity.acceleration_m_s2);
  auto write = [&](const std::optional<double>& given, double derived, const std::string& what) {
    if (given) {
      std::ostringstream v;
      v.precision(17);
      v << *given;
      return v.str();
    }
    return "\"auto\"" + (k ? "   # " + fmt_num(derived) + " m/s, " + what : std::string());
  };
  return {write(l.terminal_velocity_m_s, k ? k->terminal_velocity_m_s : 0.0,
                "the drag closure's free fall (C_d0 not calibrated)"),
          write(l.minimum_fluidization_velocity_m_s, k ? k->minimum_fluidization_velocity_m_s : 0.0,
                "Wen-Yu's")};
}

/// [column]: the cylinder.
void read_column(const toml::table& root, const std::string& source, Case& c) {
  Section s(sub(root, "column", source), "column.", source);
  c.column.diameter_m = s.number("diameter_m", c.column.diameter_m, kPositive);
  c.column.height_m = s.number("height_m", c.column.height_m, kPositive);
  s.finish();
}

/// [particles]: how many, their size and density, and how they start.
void read_particles(const toml::table& root, const std::string& source, Case& c) {
  Section s(sub(root, "particles", source), "particles.", source);
  auto& p = c.particles;
  p.count = s.integer("count", p.count, 1, 100'000'000);
  p.diameter_m = s.number("diameter_m", p.diameter_m, kPositive);
  p.density_kg_m3 = s.number("density_kg_m3", p.density_kg_m3, kPositive);
  p.initial = s.choice("initial", p.initial, {"random", "file"});
  p.file = s.choice("file", p.file, {});
  p.initial_velocity_m_s = s.number("initial_velocity_m_s", p.initial_velocity_m_s, kNonNegative);
  p.insertion_height_m = s.number("insertion_height_m", p.insertion_height_m, kNonNegative);
  p.max_initial_overlap_fraction = s.number_or_auto(
      "max_initial_overlap_fraction", p.max_initial_overlap_fraction, Range{0.0, 1.0, false, true});
  if (p.insertion_height_m > c.column.height_m)
    s.fail("insertion_height_m",
           "must not exceed column.height_m (" + fmt_num(c.column.height_m) + " m)");
  if (p.initial == "file" && p.file.empty()) s.fail("file", "is required when initial = \"file\"");
  // A file with a random start would be ignored: the user most likely meant to start from it.
  if (p.initial == "random" && !p.file.empty())
    s.fail("file",
           "is read only with initial = \"file\" (initial is \"random\"); set "
           "particles.initial = \"file\" or leave the file out");
  s.finish();
}

/// [contact]: the normal law, its restitution model, friction and the neighbour lists' skin.
void read_contact(const toml::table& root, const std::string& source, Case& c) {
  Section s(sub(root, "contact", source), "contact.", source);
  auto& k = c.contact;
  const std::string law =
      s.choice("law", "linear_spring_dashpot", {"linear_spring_dashpot", "hertz_mindlin"});
  k.law = law == "hertz_mindlin" ? NormalLaw::hertz_mindlin : NormalLaw::linear_spring_dashpot;
  k.stiffness_n_m = s.number("stiffness_n_m", k.stiffness_n_m, kPositive);
  k.young_modulus_pa = s.number("young_modulus_pa", k.young_modulus_pa, kPositive);
  k.poisson_ratio = s.number("poisson_ratio", k.poisson_ratio, Range{-1.0, 0.5, true, true});
  const Range restitution{0.0, 1.0, true, false};
  k.restitution = s.number("restitution", k.restitution, restitution);
  k.wall_restitution = s.number("wall_restitution", k.wall_restitution, restitution);
  k.repulsive_only = s.boolean("repulsive_only", k.repulsive_only);
  const std::string cal = s.choice("restitution_calibration", "textbook", {"textbook", "exact"});
  k.calibration = cal == "exact" ? RestitutionCalibration::exact : RestitutionCalibration::textbook;
  const std::string model = s.choice("restitution_model", "dry", {"dry", "wet", "lubrication"});
  k.restitution_model = model == "wet"           ? RestitutionModel::wet
                        : model == "lubrication" ? RestitutionModel::lubrication
                                                 : RestitutionModel::dry;
  k.wet_stokes_coefficient =
      s.number("wet_stokes_coefficient", k.wet_stokes_coefficient, kPositive);
  k.wet_critical_stokes = s.number("wet_critical_stokes", k.wet_critical_stokes, kNonNegative);
  k.lubrication_min_gap_m = s.number("lubrication_min_gap_m", k.lubrication_min_gap_m, kPositive);
  k.lubrication_cutoff_ratio =
      s.number("lubrication_cutoff_ratio", k.lubrication_cutoff_ratio, kPositive);
  if (k.restitution_model != RestitutionModel::dry && law == "hertz_mindlin")
    s.fail("restitution_model", "\"" + model +
                                    "\" is built on the linear spring-dashpot law only (law = "
                                    "\"hertz_mindlin\")");
  k.friction_coefficient = s.number("friction_coefficient", k.friction_coefficient, kNonNegative);
  k.wall_friction_coefficient =
      s.number("wall_friction_coefficient", k.wall_friction_coefficient, kNonNegative);
  k.tangential_stiffness_ratio =
      s.number("tangential_stiffness_ratio", k.tangential_stiffness_ratio, kPositive);
  k.skin_m = s.number("skin_m", k.skin_m, kPositive);
  k.max_overlap_fraction =
      s.number("max_overlap_fraction", k.max_overlap_fraction, Range{0.0, 1.0, true, false});
  s.finish();
}

/// [liquid]: the liquid, its drag closure and the models of the forces it exerts.
void read_liquid(const toml::table& root, const std::string& source, Case& c) {
  const toml::table* t = sub(root, "liquid", source);
  if (!t) return;
  // A [liquid] section turns the liquid on unless it says enabled = false.
  Section s(t, "liquid.", source);
  auto& l = c.liquid;
  l.enabled = s.boolean("enabled", true);
  l.superficial_velocity_m_s =
      s.number("superficial_velocity_m_s", l.superficial_velocity_m_s, kNonNegative);
  l.density_kg_m3 = s.number("density_kg_m3", l.density_kg_m3, kPositive);
  l.viscosity_pa_s = s.number("viscosity_pa_s", l.viscosity_pa_s, kPositive);
  l.terminal_velocity_m_s =
      s.number_or_auto("terminal_velocity_m_s", l.terminal_velocity_m_s, kNonNegative);
  if (l.terminal_velocity_m_s == 0.0)
    s.fail("terminal_velocity_m_s", std::string(kTerminalVelocityRule) + ", got 0");
  l.minimum_fluidization_velocity_m_s = s.number_or_auto(
      "minimum_fluidization_velocity_m_s", l.minimum_fluidization_velocity_m_s, kNonNegative);
  l.drag = pick(s, "drag_closure", l.drag, kDragClosures);
  l.drag_coefficient_update =
      pick(s, "drag_coefficient_update", l.drag_coefficient_update, kDragUpdates);
  l.formulation = pick(s, "formulation", l.formulation, kFormulations);
  l.liquid_inertia = s.boolean("liquid_inertia", l.liquid_inertia);
  l.added_mass = pick(s, "added_mass", l.added_mass, kAddedMasses);
  l.pressure_share_slip =
      pick(s, "pressure_share_slip", l.pressure_share_slip, kPressureShareSlips);
  l.mean_velocity = pick(s, "mean_velocity", l.mean_velocity, kMeanVelocities);
  l.elastic_force = pick(s, "elastic_force", l.elastic_force, kElasticForces);
  l.elastic_coefficient = s.number("elastic_coefficient", l.elastic_coefficient, kNonNegative);
  l.fluctuations = pick(s, "fluctuations", l.fluctuations, kFluctuations);
  l.fluctuation_update_steps = static_cast<int>(
      s.integer("fluctuation_update_steps", l.fluctuation_update_steps, 1, 1'000'000));
  l.buoyancy_on = s.boolean("buoyancy", l.buoyancy_on);
  l.drag_on = s.boolean("drag", l.drag_on);
  l.update_interval_s = s.number("update_interval_s", l.update_interval_s, kPositive);
  l.cell_height_m = s.number("cell_height_m", l.cell_height_m, kPositive);
  l.cell_shift_fraction =
      s.number("cell_shift_fraction", l.cell_shift_fraction, Range{0.0, 1.0, false, true});
  l.voidage = pick(s, "voidage", l.voidage, kVoidages);
  l.voidage_sigma_m = s.number("voidage_sigma_m", l.voidage_sigma_m, kNonNegative);
  l.voidage_rings = static_cast<int>(s.integer("voidage_rings", l.voidage_rings, 1, 64));
  l.ring_flux = pick(s, "ring_flux", l.ring_flux, kRingFluxes);
  l.turbulence_length_m = s.number("turbulence_length_m", l.turbulence_length_m, kPositive);
  l.duris_denominator = pick(s, "duris_denominator", l.duris_denominator, kDurisDenominators);
  l.anisotropy = pick(s, "anisotropy", l.anisotropy, kAnisotropies);
  l.axial_to_radial_ratio = s.number("axial_to_radial_ratio", l.axial_to_radial_ratio, kPositive);
  l.min_liquid_fraction =
      s.number("min_liquid_fraction", l.min_liquid_fraction, Range{0.0, 1.0, true, false});
  s.finish();
}

/// [gravity].
void read_gravity(const toml::table& root, const std::string& source, Case& c) {
  Section s(sub(root, "gravity", source), "gravity.", source);
  c.gravity.acceleration_m_s2 =
      s.number("acceleration_m_s2", c.gravity.acceleration_m_s2, kNonNegative);
  s.finish();
}

/// [time]: the run's length and its time step.
void read_time(const toml::table& root, const std::string& source, Case& c) {
  Section s(sub(root, "time", source), "time.", source);
  c.time.duration_s = s.number("duration_s", c.time.duration_s, kNonNegative);
  c.time.max_duration_s = s.number("max_duration_s", c.time.max_duration_s, kNonNegative);
  c.time.time_step_s = s.number("time_step_s", c.time.time_step_s, kPositive);
  s.finish();
}

/// [output]: what the run writes, and how often.
void read_output(const toml::table& root, const std::string& source, Case& c) {
  Section s(sub(root, "output", source), "output.", source);
  c.output.interval_s = s.number("interval_s", c.output.interval_s, kPositive);
  c.output.collisions = s.boolean("collisions", c.output.collisions);
  c.output.checkpoint_interval_s =
      s.number("checkpoint_interval_s", c.output.checkpoint_interval_s, kNonNegative);
  c.output.vtk_interval_s = s.number("vtk_interval_s", c.output.vtk_interval_s, kNonNegative);
  c.output.profile_series = s.boolean("profile_series", c.output.profile_series);
  s.finish();
}

/// [measure]: the sampling of the bed and the wall.
void read_measure(const toml::table& root, const std::string& source, Case& c) {
  Section s(sub(root, "measure", source), "measure.", source);
  auto& m = c.measure;
  m.sample_interval_s = s.number("sample_interval_s", m.sample_interval_s, kPositive);
  m.impact_speed_cutoff_m_s =
      s.number("impact_speed_cutoff_m_s", m.impact_speed_cutoff_m_s, kNonNegative);
  m.g0 = pick(s, "radial_distribution", m.g0, kRadialDistributions);
  s.finish();
}

/// Tables other than the eight are refused by name; the top level's keys once they are known.
void reject_unknown_sections(const toml::table& root, const std::string& source, Section& top) {
  static const std::vector<std::string> tables = {"column",  "particles", "contact", "liquid",
                                                  "gravity", "time",      "output",  "measure"};
  for (const auto& [k, v] : root) {
    const std::string key(k.str());
    if (v.is_table() && std::find(tables.begin(), tables.end(), key) == tables.end())
      throw InputError(source + ": [" + key + "]", "unknown section" + did_you_mean(key, tables));
  }
  top.allow(tables);
  top.finish();
}

}  // namespace

Case parse_case(std::string_view text, const std::string& source,
                const std::vector<std::string>& overrides) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    const auto& where = e.source().begin;
    throw InputError(source + ":" + std::to_string(where.line) + ":" + std::to_string(where.column),
                     std::string(e.description()));
  }
  for (const auto& o : overrides)
    apply_override(root, o, source);

  Case c;
  Section top(&root, "", source);
  c.seed = top.integer("seed", c.seed, 0, UINT64_MAX >> 1);
  c.threads = static_cast<int>(top.integer("threads", 0, 0, 4096));
  read_column(root, source, c);
  read_particles(root, source, c);
  read_contact(root, source, c);
  read_liquid(root, source, c);
  read_gravity(root, source, c);
  read_time(root, source, c);
  read_output(root, source, c);
  read_measure(root, source, c);
  reject_unknown_sections(root, source, top);
  try {
    validate(c);
  } catch (const InputError& e) {
    // Name the file, as the parser's own messages do.
    throw InputError(source + ": " + e.key(), e.reason());
  }
  return c;
}

Case read_case_file(const std::filesystem::path& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), "cannot open the input file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_case(text.str(), path.string(), overrides);
}

namespace {

/// A density under 100 kg/m^3 (foams and aerogels only) that is a solid's in g/cm^3: the likely
/// cause of a contact too short for the time step.
std::string light_particle_hint(const Case& c) {
  const double rho_p = c.particles.density_kg_m3;
  if (!(rho_p < 100.0 && rho_p * 1000.0 <= kDensestSolid)) return {};
  return "; or is particles.density_kg_m3 = " + fmt_num(rho_p) + " a density in g/cm^3? " +
         fmt_num(rho_p) + " g/cm^3 is " + fmt_num(rho_p * 1000.0) + " kg/m^3";
}

/// Densities out of reach of any solid, or under the liquid's, are named before the time step
/// they would also upset (a light particle's short contact): most likely a slip in units.
void validate_particle_density(const Case& c) {
  const double rho_p = c.particles.density_kg_m3;
  if (rho_p > kDensestSolid)
    throw InputError("particles.density_kg_m3",
                     fmt_num(rho_p) +
                         " kg/m^3 is above the densest solid (osmium, 22590 kg/m^3): a density "
                         "in g/m^3? (glass is 2500 kg/m^3)");
  const auto& l = c.liquid;
  if (!l.enabled || rho_p > l.density_kg_m3) return;
  std::string hint;
  if (rho_p * 1000.0 > l.density_kg_m3 && rho_p * 1000.0 <= kDensestSolid)
    hint = "; " + fmt_num(rho_p) + " looks like g/cm^3: " + fmt_num(rho_p) + " g/cm^3 is " +
           fmt_num(rho_p * 1000.0) + " kg/m^3";
  throw InputError("particles.density_kg_m3",
                   fmt_num(rho_p) + " kg/m^3 must exceed the liquid's density (" +
                       fmt_num(l.density_kg_m3) +
                       " kg/m^3): lighter particles float and never fluidize" + hint);
}

/// restitution_model = "lubrication": the liquid on, no friction, h_min below h_max, the side
/// wall's film short of the axis, and a time step that resolves the film's damping at h_min.
void validate_lubrication(const Case& c) {
  const auto& k = c.contact;
  if (k.restitution_model != RestitutionModel::lubrication) return;
  if (!c.liquid.enabled)
    throw InputError("contact.restitution_model",
                     "\"lubrication\" needs the liquid (a [liquid] section): the film's force "
                     "takes its viscosity");
  if (k.friction())
    throw InputError(k.friction_coefficient > 0.0 ? "contact.friction_coefficient"
                                                  : "contact.wall_friction_coefficient",
                     "restitution_model = \"lubrication\" is frictionless: no tangential spring "
                     "acts across the film");
  const double r = 0.5 * c.particles.diameter_m;
  const double pair_max_gap = k.lubrication_cutoff_ratio * 0.5 * r;  // equal spheres: R* = r/2
  if (k.lubrication_min_gap_m >= pair_max_gap)
    throw InputError("contact.lubrication_min_gap_m",
                     fmt_num(k.lubrication_min_gap_m) +
                         " m is not below the film's cut-off between two spheres, h_max = "
                         "lubrication_cutoff_ratio R* = " +
                         fmt_num(pair_max_gap) + " m");
  if ((1.0 + k.lubrication_cutoff_ratio) * r >= c.column.radius_m())
    throw InputError("contact.lubrication_cutoff_ratio",
                     "the side wall's film (h_max = " + fmt_num(k.lubrication_cutoff_ratio * r) +
                         " m) would reach the column's axis");
  // The film's damping γ = 6 π μ R*² / h, updated explicitly: γ Δt / m* ≤ 1 at h_min, as for the
  // contact damping. A wall (m* = m, R* = r) is twice as stiff as a pair (m/2, r/2).
  const double m = c.particles.density_kg_m3 * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const double worst = 6.0 * std::numbers::pi * c.liquid.viscosity_pa_s * r * r *
                       c.time.time_step_s / (m * k.lubrication_min_gap_m);
  if (worst > 1.0)
    throw InputError("time.time_step_s",
                     fmt_num(c.time.time_step_s) + " s is too long for the lubrication film at " +
                         "h_min = " + fmt_num(k.lubrication_min_gap_m) +
                         " m (6 pi mu r^2 dt / (m h_min) = " + fmt_num(worst) +
                         " > 1); use at most " + fmt_num(c.time.time_step_s / worst) +
                         " s, or a larger contact.lubrication_min_gap_m");
}

// The keys of the liquid's momentum and of the pressure-gradient share (docs/theory.md §4.10).
void validate_liquid_momentum(const LiquidSettings& l) {
  if (l.pressure_share_slip == PressureShareSlip::mean &&
      l.formulation != BuoyancyDragFormulation::consistent)
    throw InputError("liquid.pressure_share_slip",
                     "\"mean\" splits the drag over the liquid fraction of formulation = "
                     "\"consistent\"; formulation = \"" +
                         std::string(l.formulation == BuoyancyDragFormulation::paper_literal
                                         ? "paper_literal"
                                         : "pressure_gradient") +
                         "\" has no such share");
  if (l.pressure_share_slip == PressureShareSlip::mean &&
      l.drag_coefficient_update == DragCoefficientUpdate::interval)
    throw InputError("liquid.pressure_share_slip",
                     "\"mean\" needs drag_coefficient_update = \"every_step\" (the held "
                     "coefficient was taken from the whole slip)");
  if (l.ring_flux == RingFlux::equal_pressure_gradient && l.voidage != VoidageChoice::ring_cells)
    throw InputError("liquid.ring_flux",
                     "\"equal_pressure_gradient\" splits the flux between the rings of voidage = "
                     "\"ring_cells\"; voidage = \"" +
                         name_of(l.voidage, kVoidages) + "\" has no rings");
  if (l.ring_flux == RingFlux::equal_pressure_gradient &&
      l.mean_velocity != MeanLiquidVelocity::volume_flux)
    throw InputError("liquid.ring_flux",
                     "\"equal_pressure_gradient\" splits the liquid's volume flux: it needs "
                     "mean_velocity = \"volume_flux\" (Eq. 11 has no flux to split)");
  // A shifted grid's end cells are cut by the bottom and the lid; the ring split takes whole cells.
  if (l.cell_shift_fraction > 0.0 && l.ring_flux == RingFlux::equal_pressure_gradient)
    throw InputError("liquid.cell_shift_fraction",
                     "a shifted grid's end cells are cut; ring_flux = \"equal_pressure_gradient\" "
                     "splits whole cells; use 0");
}

/// The particles fit in the column, and fit in the volume they are inserted into.
void validate_fit(const Case& c) {
  const double d = c.particles.diameter_m;
  if (d >= c.column.diameter_m)
    throw InputError("particles.diameter_m", "a particle of " + fmt_num(d) +
                                                 " m does not fit in a column of diameter " +
                                                 fmt_num(c.column.diameter_m) + " m");
  if (d >= c.column.height_m)
    throw InputError("particles.diameter_m", "a particle of " + fmt_num(d) +
                                                 " m does not fit under the lid at " +
                                                 fmt_num(c.column.height_m) + " m");
  if (c.particles.initial == "random" && c.particles.insertion_height_m > 0.0 &&
      c.particles.insertion_height_m <= d)
    throw InputError("particles.insertion_height_m",
                     fmt_num(c.particles.insertion_height_m) +
                         " m leaves no room for the centres of particles of " + fmt_num(d) +
                         " m: it must exceed the particle diameter");
  const double volume = std::numbers::pi / 6.0 * d * d * d;
  const double fill_height =
      c.particles.insertion_height_m > 0.0 ? c.particles.insertion_height_m : c.column.height_m;
  const double fraction =
      static_cast<double>(c.particles.count) * volume / (c.column.cross_section_m2() * fill_height);
  if (c.particles.initial == "random" && fraction > 0.64)
    throw InputError(
        "particles.count",
        std::to_string(c.particles.count) + " particles would fill " + fmt_num(fraction) +
            " of the volume they are inserted into, above random close packing (0.64)");
}

/// The time step resolves the shortest contact: at least 20 steps per contact.
void validate_contact_time(const Case& c) {
  const double d = c.particles.diameter_m;
  const double volume = std::numbers::pi / 6.0 * d * d * d;
  const double m = c.particles.density_kg_m3 * volume;
  double t_contact = 0.0;
  std::string law_keys;
  if (c.contact.law == NormalLaw::linear_spring_dashpot) {
    const auto law = LinearSpringDashpot::from_restitution(
        c.contact.stiffness_n_m, std::min(c.contact.restitution, c.contact.wall_restitution),
        c.contact.repulsive_only, c.contact.calibration);
    t_contact = law.contact_time(0.5 * m);  // particle-particle: m* = m/2
    law_keys = "contact.stiffness_n_m = " + fmt_num(c.contact.stiffness_n_m) + " N/m";
  } else {
    const auto law =
        HertzMindlin::from_material(c.contact.young_modulus_pa, c.contact.poisson_ratio, 1.0, true);
    // Hertz contacts shorten with impact speed: take the fastest plausible impact, a fall through
    // the whole column on top of the initial speed, and at least 1 m/s.
    const double v =
        std::max({1.0, std::sqrt(2.0 * c.gravity.acceleration_m_s2 * c.column.height_m) +
                           std::sqrt(3.0) * c.particles.initial_velocity_m_s});
    t_contact = law.elastic_contact_time(0.5 * m, 0.25 * d, v);
    law_keys = "contact.young_modulus_pa = " + fmt_num(c.contact.young_modulus_pa) + " Pa";
  }
  if (c.time.time_step_s > t_contact / 20.0)
    throw InputError("time.time_step_s",
                     fmt_num(c.time.time_step_s) + " s is over 1/20 of the contact time " +
                         fmt_num(t_contact) + " s (" + law_keys + "); use a time step of at most " +
                         fmt_num(t_contact / 20.0) + " s" + light_particle_hint(c));
}

/// The linear law's damping, updated explicitly, stays stable at this time step.
void validate_contact_damping(const Case& c) {
  const double d = c.particles.diameter_m;
  const double volume = std::numbers::pi / 6.0 * d * d * d;
  const double m = c.particles.density_kg_m3 * volume;
  // The explicit update of the half-step velocity decays monotonically only while
  // γ Δt / m* = 2 ζ ω0 Δt ≤ 1 (it blows up past 2). Over-damped contacts (small e with the
  // exact calibration, the slowest wet impacts) can break this while t_c/20 holds: their t_c
  // includes the slow parting. The pair (m* = m/2) is the tighter.
  double zeta = 0.0;
  std::string what = "the contact damping";
  if (c.contact.restitution_model == RestitutionModel::wet) {
    zeta = WetLinearSpringDashpot{c.contact.stiffness_n_m, c.contact.repulsive_only, {}, false}
               .max_damping_ratio();
    what = "the wet restitution's strongest damping";
  } else {
    for (double e : {c.contact.restitution, c.contact.wall_restitution})
      zeta = std::max(
          zeta, LinearSpringDashpot::from_restitution(
                    c.contact.stiffness_n_m, e, c.contact.repulsive_only, c.contact.calibration)
                    .damping_ratio);
  }
  const double omega0 = std::sqrt(c.contact.stiffness_n_m / (0.5 * m));
  const double worst = 2.0 * zeta * omega0 * c.time.time_step_s;
  if (worst > 1.0)
    throw InputError("time.time_step_s",
                     fmt_num(c.time.time_step_s) + " s is too long for " + what +
                         " (zeta = " + fmt_num(zeta) + ": gamma dt / m* = " + fmt_num(worst) +
                         " > 1); use at most " + fmt_num(c.time.time_step_s / worst) + " s");
}

/// [liquid]: the cells hold particles, the voidage models' widths, the drag's constants.
void validate_liquid(const Case& c) {
  if (!c.liquid.enabled) return;
  const double d = c.particles.diameter_m;
  const auto& l = c.liquid;
  if (l.cell_height_m > c.column.height_m)
    throw InputError("liquid.cell_height_m", "is taller than the column");
  // The cells fill the column in a whole number: the height that is used, not the one asked.
  const double used = AxialCells(c.column, l.cell_height_m).cell_height_m();
  if (used < d)
    throw InputError("liquid.cell_height_m",
                     fmt_num(l.cell_height_m) + " m (" + fmt_num(used) +
                         " m once a whole number of cells fills the column) is under the "
                         "particle diameter " +
                         fmt_num(d) + " m: a cell must be able to hold a particle");
  if (l.voidage == VoidageChoice::particle_kernel && !(l.voidage_sigma_m >= 0.25 * d))
    throw InputError("liquid.voidage_sigma_m",
                     "the 3-D particle kernel needs a width of at least a quarter diameter (" +
                         fmt_num(0.25 * d) + " m), got " + fmt_num(l.voidage_sigma_m) + " m");
  const double thinnest_ring_m =
      RingCellsVoidage::thinnest_ring_m(c.column.radius_m(), l.voidage_rings);
  if (l.voidage == VoidageChoice::ring_cells && thinnest_ring_m < 0.5 * d)
    throw InputError("liquid.voidage_rings",
                     std::to_string(l.voidage_rings) + " equal-area rings make the outermost " +
                         fmt_num(thinnest_ring_m) + " m wide, under half a particle diameter (" +
                         fmt_num(0.5 * d) +
                         " m): a ring that thin holds slivers of spheres, not particles");
  if (l.terminal_velocity_m_s && !(*l.terminal_velocity_m_s > 0.0))
    throw InputError("liquid.terminal_velocity_m_s", std::string(kTerminalVelocityRule) + ", got " +
                                                         fmt_num(*l.terminal_velocity_m_s));
  if (!(c.gravity.acceleration_m_s2 > 0.0))
    throw InputError("gravity.acceleration_m_s2",
                     "must be > 0 with a liquid (the correlations need it)");
  if (l.update_interval_s < c.time.time_step_s)
    throw InputError("liquid.update_interval_s",
                     "must be at least one time step (" + fmt_num(c.time.time_step_s) + " s)");
  const double interval_steps = std::max(1.0, std::round(l.update_interval_s / c.time.time_step_s));
  if (static_cast<double>(l.fluctuation_update_steps) > interval_steps)
    throw InputError("liquid.fluctuation_update_steps",
                     std::to_string(l.fluctuation_update_steps) +
                         " steps is longer than the updating interval (" + fmt_num(interval_steps) +
                         " steps): u' would skip intervals whose strength it must take");
  // "auto" needs a free fall of the closure: refused here, before any time is spent.
  liquid_constants(l, d, c.particles.density_kg_m3, c.gravity.acceleration_m_s2);
  validate_liquid_momentum(l);
}

/// Every duration and interval is a count of time steps a run can hold.
void validate_step_counts(const Case& c) {
  // Every duration and interval becomes a whole number of steps, llround(t / dt): at most 2^53,
  // the counts a double holds exactly (the time of a step is its count times dt), far inside the
  // 64-bit counters (a count past 2^63 does not fit the integer at all).
  const double dt = c.time.time_step_s;
  std::vector<std::pair<const char*, double>> counted = {
      {"time.duration_s", c.time.duration_s},
      {"time.max_duration_s", c.time.max_duration_s},
      {"output.interval_s", c.output.interval_s},
      {"output.checkpoint_interval_s", c.output.checkpoint_interval_s},
      {"output.vtk_interval_s", c.output.vtk_interval_s},
      {"measure.sample_interval_s", c.measure.sample_interval_s}};
  if (c.liquid.enabled)
    counted.emplace_back("liquid.update_interval_s", c.liquid.update_interval_s);
  constexpr double kMaxSteps = 9007199254740992.0;  // 2^53
  for (const auto& [key, seconds] : counted)
    if (!(seconds / dt <= kMaxSteps))
      throw InputError(
          key,
          fmt_num(seconds) + " s is " + fmt_num(seconds / dt) + " time steps of " + fmt_num(dt) +
              " s (time.time_step_s), more than a run counts (2^53 = " + fmt_num(kMaxSteps) + ")");
}

/// The durations agree with each other, every interval is at least one step.
void validate_intervals(const Case& c) {
  if (c.time.max_duration_s > 0.0 && c.time.duration_s <= 0.0)
    throw InputError("time.max_duration_s",
                     "needs time.duration_s > 0 (the run is checked for a steady state at its "
                     "duration and every quarter of it after)");
  if (c.time.max_duration_s > 0.0 && c.time.max_duration_s < c.time.duration_s)
    throw InputError("time.max_duration_s",
                     fmt_num(c.time.max_duration_s) + " s is shorter than time.duration_s (" +
                         fmt_num(c.time.duration_s) + " s); 0 turns the extension off");
  if (c.output.interval_s < c.time.time_step_s)
    throw InputError("output.interval_s",
                     "must be at least one time step (" + fmt_num(c.time.time_step_s) + " s)");
  for (const auto& [key, interval] :
       {std::pair{"output.checkpoint_interval_s", c.output.checkpoint_interval_s},
        std::pair{"output.vtk_interval_s", c.output.vtk_interval_s}})
    if (interval > 0.0 && interval < c.time.time_step_s)
      throw InputError(key, "must be 0 (none) or at least one time step (" +
                                fmt_num(c.time.time_step_s) + " s)");
  if (c.measure.sample_interval_s < c.time.time_step_s)
    throw InputError("measure.sample_interval_s",
                     "must be at least one time step (" + fmt_num(c.time.time_step_s) + " s)");
}

}  // namespace

void validate(const Case& c) {
  validate_fit(c);
  validate_particle_density(c);
  validate_contact_time(c);
  if (c.contact.law == NormalLaw::linear_spring_dashpot) validate_contact_damping(c);
  validate_lubrication(c);
  if (c.contact.restitution_model == RestitutionModel::wet && !c.liquid.enabled)
    throw InputError("contact.restitution_model",
                     "\"wet\" needs the liquid (a [liquid] section): the Stokes number of a "
                     "collision takes its viscosity");
  validate_liquid(c);
  validate_step_counts(c);
  validate_intervals(c);
}

bool describes_case(std::string_view case_toml, const Case& c) {
  try {
    return to_toml(parse_case(case_toml, "case.toml")) == to_toml(c);
  } catch (const InputError&) {
    return false;
  }
}

namespace {

/// A TOML string: in quotes, with quotes and backslashes escaped.
std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') q += '\\';
    q += ch;
  }
  return q + "\"";
}

/// to_toml's [contact] and [liquid] (the liquid's "auto" keys with the values they resolve to).
void write_contact(std::ostream& o, const Case& c) {
  const auto& k = c.contact;
  o << "[contact]\nlaw = "
    << quoted(k.law == NormalLaw::hertz_mindlin ? "hertz_mindlin" : "linear_spring_dashpot")
    << "\nstiffness_n_m = " << k.stiffness_n_m << "\nyoung_modulus_pa = " << k.young_modulus_pa
    << "\npoisson_ratio = " << k.poisson_ratio << "\nrestitution = " << k.restitution
    << "\nwall_restitution = " << k.wall_restitution
    << "\nrepulsive_only = " << (k.repulsive_only ? "true" : "false")
    << "\nrestitution_calibration = "
    << quoted(k.calibration == RestitutionCalibration::exact ? "exact" : "textbook")
    << "\nrestitution_model = "
    << quoted(k.restitution_model == RestitutionModel::wet           ? "wet"
              : k.restitution_model == RestitutionModel::lubrication ? "lubrication"
                                                                     : "dry")
    << "\nwet_stokes_coefficient = " << k.wet_stokes_coefficient
    << "\nwet_critical_stokes = " << k.wet_critical_stokes
    << "\nlubrication_min_gap_m = " << k.lubrication_min_gap_m
    << "\nlubrication_cutoff_ratio = " << k.lubrication_cutoff_ratio
    << "\nfriction_coefficient = " << k.friction_coefficient
    << "\nwall_friction_coefficient = " << k.wall_friction_coefficient
    << "\ntangential_stiffness_ratio = " << k.tangential_stiffness_ratio
    << "\nskin_m = " << k.skin_m << "\nmax_overlap_fraction = " << k.max_overlap_fraction << "\n\n";
}

void write_liquid(std::ostream& o, const Case& c) {
  const auto& l = c.liquid;
  const ResolvedLiquidKeys resolved = resolved_liquid_keys(c);
  o << "[liquid]\nenabled = " << (l.enabled ? "true" : "false")
    << "\nsuperficial_velocity_m_s = " << l.superficial_velocity_m_s
    << "\ndensity_kg_m3 = " << l.density_kg_m3 << "\nviscosity_pa_s = " << l.viscosity_pa_s
    << "\nterminal_velocity_m_s = " << resolved.terminal_velocity
    << "\nminimum_fluidization_velocity_m_s = " << resolved.minimum_fluidization_velocity
    << "\ndrag_closure = " << quoted(name_of(l.drag, kDragClosures))
    << "\ndrag_coefficient_update = " << quoted(name_of(l.drag_coefficient_update, kDragUpdates))
    << "\nformulation = " << quoted(name_of(l.formulation, kFormulations))
    << "\nliquid_inertia = " << (l.liquid_inertia ? "true" : "false")
    << "\nadded_mass = " << quoted(name_of(l.added_mass, kAddedMasses))
    << "\npressure_share_slip = " << quoted(name_of(l.pressure_share_slip, kPressureShareSlips))
    << "\nmean_velocity = " << quoted(name_of(l.mean_velocity, kMeanVelocities))
    << "\nelastic_force = " << quoted(name_of(l.elastic_force, kElasticForces))
    << "\nelastic_coefficient = " << l.elastic_coefficient
    << "\nfluctuations = " << quoted(name_of(l.fluctuations, kFluctuations))
    << "\nfluctuation_update_steps = " << l.fluctuation_update_steps
    << "\nbuoyancy = " << (l.buoyancy_on ? "true" : "false")
    << "\ndrag = " << (l.drag_on ? "true" : "false")
    << "\nupdate_interval_s = " << l.update_interval_s << "\ncell_height_m = " << l.cell_height_m
    << "\ncell_shift_fraction = " << l.cell_shift_fraction
    << "\nvoidage = " << quoted(name_of(l.voidage, kVoidages))
    << "\nvoidage_sigma_m = " << l.voidage_sigma_m << "\nvoidage_rings = " << l.voidage_rings
    << "\nring_flux = " << quoted(name_of(l.ring_flux, kRingFluxes))
    << "\nturbulence_length_m = " << l.turbulence_length_m
    << "\nduris_denominator = " << quoted(name_of(l.duris_denominator, kDurisDenominators))
    << "\nanisotropy = " << quoted(name_of(l.anisotropy, kAnisotropies))
    << "\naxial_to_radial_ratio = " << l.axial_to_radial_ratio
    << "\nmin_liquid_fraction = " << l.min_liquid_fraction << "\n\n";
}

}  // namespace

std::string to_toml(const Case& c) {
  std::ostringstream o;
  o.precision(17);
  o << "# lfb case: every key written out (the resolved input of this run)\n";
  o << "seed = " << c.seed << "\n";
  o << "threads = " << c.threads << "\n\n";
  o << "[column]\ndiameter_m = " << c.column.diameter_m << "\nheight_m = " << c.column.height_m
    << "\n\n";
  const auto& p = c.particles;
  o << "[particles]\ncount = " << p.count << "\ndiameter_m = " << p.diameter_m
    << "\ndensity_kg_m3 = " << p.density_kg_m3 << "\ninitial = " << quoted(p.initial)
    << "\nfile = " << quoted(p.file) << "\ninitial_velocity_m_s = " << p.initial_velocity_m_s
    << "\ninsertion_height_m = " << p.insertion_height_m << "\nmax_initial_overlap_fraction = ";
  if (p.max_initial_overlap_fraction)
    o << *p.max_initial_overlap_fraction;
  else
    o << "\"auto\"   # contact.max_overlap_fraction";
  o << "\n\n";
  write_contact(o, c);
  write_liquid(o, c);
  o << "[gravity]\nacceleration_m_s2 = " << c.gravity.acceleration_m_s2 << "\n\n";
  o << "[time]\nduration_s = " << c.time.duration_s
    << "\nmax_duration_s = " << c.time.max_duration_s << "\ntime_step_s = " << c.time.time_step_s
    << "\n\n";
  o << "[output]\ninterval_s = " << c.output.interval_s
    << "\ncollisions = " << (c.output.collisions ? "true" : "false")
    << "\ncheckpoint_interval_s = " << c.output.checkpoint_interval_s
    << "\nvtk_interval_s = " << c.output.vtk_interval_s
    << "\nprofile_series = " << (c.output.profile_series ? "true" : "false") << "\n\n";
  o << "[measure]\nsample_interval_s = " << c.measure.sample_interval_s
    << "\nimpact_speed_cutoff_m_s = " << c.measure.impact_speed_cutoff_m_s
    << "\nradial_distribution = " << quoted(name_of(c.measure.g0, kRadialDistributions)) << "\n";
  return o.str();
}

}  // namespace lfb
