// hdmm.SelectionProblem, hdmm.select and hdmm.evaluate_candidates: the selection of the CLI's
// `hdmm select` (io/selection_run.hpp), set up once from a config and a catalogue, then searched
// or asked to evaluate given part choices, with the GIL released while they compute.
#include <map>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "hdmm/io/catalogue_config.hpp"
#include "hdmm/io/config_document.hpp"
#include "hdmm/io/selection_run.hpp"
#include "hdmm/io/study_run.hpp"

namespace hdmm::python {
namespace {

using io::ConfigDocument;

// What the search and the evaluations point into: built once, never changed or moved.
struct SelectionSetup {
  std::string config_name, catalogue_folder;
  io::StudyInputs inputs;
  IkResult motion;
  io::SelectionOptions options;
  selection::Catalogue catalogue;
  selection::SelectionProblem problem;  // points into inputs.model and motion
  std::vector<std::string> warnings;    // the motion's
  // Catalogue ids to their indices in the catalogue.
  std::map<std::string, std::size_t> motors, gearheads, screws;
};

struct Problem {
  std::shared_ptr<const SelectionSetup> setup;
};

struct SelectionResult {
  std::shared_ptr<const SelectionSetup> setup;  // the designs point into it
  io::SelectionRun run;
  std::string selection_json;  // io::writeSelectionJson: the CLI's selection.json
};

struct Selection {
  std::shared_ptr<const SelectionResult> result;
  py::object summary;  // selection_json parsed, on first use
};

template <class Entry>
std::map<std::string, std::size_t> indexById(const std::vector<Entry>& entries) {
  std::map<std::string, std::size_t> out;
  for (std::size_t i = 0; i < entries.size(); ++i) out.emplace(entries[i].id, i);
  return out;
}

// The loads in the order of `hdmm select`, each with its one-line ConfigError: the study (with
// the trajectory and emla), the selection section, the catalogue, then the motion.
Problem makeProblem(const ConfigDocument& config, const py::object& catalogue_folder) {
  const ConfigDocument doc = config;  // a copy: the caller's may change while this runs
  const std::string folder =
      py::module_::import("os").attr("fspath")(catalogue_folder).cast<std::string>();
  auto setup = std::make_shared<SelectionSetup>();
  {
    py::gil_scoped_release release;
    SelectionSetup& s = *setup;
    s.config_name = doc.name();
    s.catalogue_folder = folder;
    s.inputs = doc.load({.trajectory = true, .emla = true}, &checkPythonSignals);
    s.options = io::loadSelectionOptions(doc.root(), s.inputs.sweep.payloads_kg.back());
    s.catalogue = io::loadCatalogue(folder, &checkPythonSignals);
    s.motion = io::solveStudyMotion(doc.name(), s.inputs,
                                    [&s](const std::string& w) { s.warnings.push_back(w); });
    s.problem = io::studySelectionProblem(s.inputs, s.motion, s.options);
    s.motors = indexById(s.catalogue.motors);
    s.gearheads = indexById(s.catalogue.gearheads);
    s.screws = indexById(s.catalogue.screws);
  }
  return Problem{std::move(setup)};
}

Selection runSelect(const Problem& self, const std::optional<std::string>& search) {
  io::SelectionOptions options = self.setup->options;
  if (search) {
    if (*search == "exhaustive")
      options.search = io::SearchMethod::Exhaustive;
    else if (*search == "nsga2")
      options.search = io::SearchMethod::Nsga2;
    else
      throw py::value_error("search: got \"" + *search +
                            "\", expected exhaustive or nsga2 (or None: the config's)");
  }
  auto result = std::make_shared<SelectionResult>();
  result->setup = self.setup;
  {
    py::gil_scoped_release release;
    const SelectionSetup& s = *self.setup;
    result->run = io::runSelection(s.problem, s.catalogue, options, s.config_name,
                                   s.catalogue_folder, &checkPythonSignals);
    std::ostringstream json;
    io::writeSelectionJson(json, result->run.report);
    result->selection_json = json.str();
  }
  return Selection{std::move(result), py::none()};
}

// One evaluation as Python sees it: the objectives, the binding check, and per actuator (by
// name) its parts' ids, energy per cycle, mass, price and every check's utilisation by key.
py::dict evaluationDict(const selection::CandidateEvaluation& c) {
  py::dict out;
  out["feasible"] = c.feasible();
  out["energy_J"] = c.energy_J;
  out["peak_dc_power_W"] = c.peak_dc_power_W;
  out["shift_energy_J"] = c.shift_energy_J;
  out["mass_kg"] = c.mass_kg;
  out["price_EUR"] = c.price_EUR;
  out["binding"] = pyText(c.binding);
  out["binding_utilisation_percent"] = c.binding_utilisation_percent;
  py::dict parts, actuators;
  for (const selection::ActuatorEvaluation& a : c.actuators) {
    parts[pyText(a.emla.name)] = py::dict(py::arg("motor") = pyText(a.parts.motor->id),
                                          py::arg("gearhead") = pyText(a.parts.gearhead->id),
                                          py::arg("screw") = pyText(a.parts.screw->id));
    py::dict checks;
    for (const selection::CheckValue& v : selection::checksOf(a))
      checks[v.key] = v.utilisation_percent;
    actuators[pyText(a.emla.name)] =
        py::dict(py::arg("energy_J") = a.summary.energy_J, py::arg("mass_kg") = a.mass_kg,
                 py::arg("price_EUR") = a.price_EUR, py::arg("pass") = a.pass(),
                 py::arg("checks_utilisation_percent") = checks);
  }
  out["parts"] = parts;
  out["actuators"] = actuators;
  return out;
}

py::dict designDict(const io::SelectedDesign& d, std::optional<std::size_t> rank) {
  py::dict out;
  out["rank"] = rank ? py::object(py::int_(*rank)) : py::object(py::none());
  out["on_front"] = d.on_front;
  out["config"] =
      d.config_file.empty() ? py::object(py::none()) : py::object(pyText(d.config_file));
  for (const auto& [key, value] : evaluationDict(d.evaluation)) out[key] = value;
  return out;
}

py::list designList(const Selection& self, bool front_only) {
  py::list out;
  const std::vector<io::SelectedDesign>& designs = self.result->run.report.designs;
  for (std::size_t i = 0; i < designs.size(); ++i)
    if (!front_only || designs[i].on_front) out.append(designDict(designs[i], i + 1));
  return out;
}

std::string typeName(const py::handle& o) { return py::str(py::type::of(o).attr("__name__")); }

// One actuator's parts: (motor, gearhead, screw) ids, or a mapping of exactly those keys.
selection::PartChoice partChoice(const SelectionSetup& s, const std::string& actuator,
                                 const py::handle& value) {
  std::vector<std::pair<const char*, py::object>> named;
  if (py::isinstance<py::dict>(value)) {
    const py::dict d = py::reinterpret_borrow<py::dict>(value);
    for (const auto& [key, v] : d) {
      const std::string k = py::str(key);
      if (k != "motor" && k != "gearhead" && k != "screw")
        throw py::value_error(actuator + ": got the key \"" + k +
                              "\", expected motor, gearhead and screw");
    }
    for (const char* field : {"motor", "gearhead", "screw"}) {
      if (!d.contains(field))
        throw py::value_error(actuator + ": no " + field + ", expected motor, gearhead and screw");
      named.emplace_back(field, d[field]);
    }
  } else if ((py::isinstance<py::tuple>(value) || py::isinstance<py::list>(value)) &&
             py::len(value) == 3) {
    const py::sequence seq = py::reinterpret_borrow<py::sequence>(value);
    named = {{"motor", seq[0]}, {"gearhead", seq[1]}, {"screw", seq[2]}};
  } else {
    throw py::value_error(actuator + ": got a " + typeName(value) +
                          ", expected (motor, gearhead, screw) catalogue ids or a dict of them");
  }
  selection::PartChoice choice;
  for (const auto& [field, v] : named) {
    if (!py::isinstance<py::str>(v))
      throw py::value_error(actuator + "." + field + ": got a " + typeName(v) +
                            ", expected a catalogue id (str)");
    const std::string id = v.cast<std::string>();
    const std::string f = field;
    const auto& index = f == "motor" ? s.motors : f == "gearhead" ? s.gearheads : s.screws;
    const auto found = index.find(id);
    if (found == index.end())
      throw py::value_error(actuator + "." + f + ": got \"" + id +
                            "\", expected the id of one of the " + std::to_string(index.size()) +
                            " entries of " + s.catalogue_folder + "/" + f + "s.yaml");
    (f == "motor"      ? choice.motor
     : f == "gearhead" ? choice.gearhead
                       : choice.screw) = found->second;
  }
  return choice;
}

// A candidate: a dict from every actuator's name to its parts.
std::vector<selection::PartChoice> candidateChoice(const SelectionSetup& s, const py::handle& c) {
  if (!py::isinstance<py::dict>(c))
    throw py::value_error("a candidate: got a " + typeName(c) +
                          ", expected a dict from actuator names to their parts");
  const py::dict d = py::reinterpret_borrow<py::dict>(c);
  const std::vector<Actuator>& actuators = s.inputs.model.actuators;
  for (const auto& [key, v] : d) {
    const std::string k = py::str(key);
    bool known = false;
    for (const Actuator& a : actuators) known = known || a.name == k;
    if (!known) throw py::value_error(k + ": not an actuator of " + s.config_name);
  }
  std::vector<selection::PartChoice> choice;
  for (const Actuator& a : actuators) {
    if (!d.contains(a.name)) throw py::value_error(a.name + ": no parts given for this actuator");
    choice.push_back(partChoice(s, a.name, d[py::str(a.name)]));
  }
  return choice;
}

// Every candidate's actuators and part ids, checked as evaluate checks them, nothing evaluated.
void checkCandidates(const Problem& self, const py::iterable& candidates) {
  for (const py::handle& c : candidates) candidateChoice(*self.setup, c);
}

py::list evaluate(const Problem& self, const py::iterable& candidates) {
  const SelectionSetup& s = *self.setup;
  std::vector<std::vector<selection::PartChoice>> choices;
  for (const py::handle& c : candidates) choices.push_back(candidateChoice(s, c));
  std::vector<selection::CandidateEvaluation> evaluations;
  evaluations.reserve(choices.size());
  {
    py::gil_scoped_release release;
    for (const std::vector<selection::PartChoice>& choice : choices) {
      checkPythonSignals();
      evaluations.push_back(selection::evaluateCandidate(s.problem, s.catalogue, choice));
    }
  }
  py::list out;
  for (const selection::CandidateEvaluation& e : evaluations) out.append(evaluationDict(e));
  return out;
}

py::list actuatorNameList(const SelectionSetup& s) {
  py::list names;
  for (const Actuator& a : s.inputs.model.actuators) names.append(pyText(a.name));
  return names;
}

py::list textList(const std::vector<std::string>& lines) {
  py::list out;
  for (const std::string& line : lines) out.append(pyText(line));
  return out;
}

}  // namespace

void bindSelect(py::module_& m) {
  py::class_<Selection>(m, "Selection",
                        "The results of hdmm.select: .summary (selection.json of `hdmm select` "
                        "as a dict), .designs, .front, .closest.")
      .def_property_readonly(
          "summary",
          [](Selection& self) {
            if (self.summary.is_none())
              self.summary =
                  py::module_::import("json").attr("loads")(pyText(self.result->selection_json));
            return self.summary;
          },
          "The CLI's selection.json as a dict (the same numbers, bit for bit, but search_s, "
          "the search's wall time in s).")
      .def_property_readonly(
          "selection_json",
          [](const Selection& self) { return pyText(self.result->selection_json); },
          "The text of selection.json, as `hdmm select` writes it.")
      .def_property_readonly(
          "designs", [](const Selection& self) { return designList(self, false); },
          "The kept feasible designs, best first, as dicts (units in the keys).")
      .def_property_readonly(
          "front", [](const Selection& self) { return designList(self, true); },
          "The designs on the Pareto front.")
      .def_property_readonly(
          "closest",
          [](const Selection& self) -> py::object {
            const auto& closest = self.result->run.report.closest;
            return closest ? py::object(designDict(*closest, std::nullopt))
                           : py::object(py::none());
          },
          "When no design is feasible: the candidate of the lowest binding utilisation (a dict "
          "as .designs', rank None); else None.")
      .def_property_readonly(
          "exact", [](const Selection& self) { return self.result->run.report.exact; },
          "The front and .closest are exact for the whole catalogue (an exhaustive search); "
          "False for NSGA-II or when .search_notes says why not.")
      .def_property_readonly(
          "search_notes",
          [](const Selection& self) { return textList(self.result->run.report.search_notes); },
          "Why the search is not exact, one line each.")
      .def_property_readonly(
          "feasible",
          [](const Selection& self) { return !self.result->run.report.designs.empty(); },
          "At least one design passes every check.");

  // After Selection, so that the signature of select() names its type.
  py::class_<Problem>(m, "SelectionProblem",
                      "The selection problem of `hdmm select`, set up once (the study, the "
                      "selection section, the catalogue, the motion): select() searches it, "
                      "evaluate() evaluates given part choices on it.")
      .def(py::init(&makeProblem), py::arg("config"), py::arg("catalogue_folder"),
           "Sets up the problem of a Config (with a selection section) and a catalogue folder "
           "(motors.yaml, gearheads.yaml, screws.yaml). Raises ConfigError as `hdmm select` "
           "does.")
      .def("select", &runSelect, py::kw_only(), py::arg("search") = py::none(),
           "Searches the catalogue as `hdmm select` does; search: \"exhaustive\", \"nsga2\" or "
           "None (the config's selection.search).")
      .def("evaluate", &evaluate, py::arg("candidates"),
           "Evaluates candidates (dicts from every actuator's name to its (motor, gearhead, "
           "screw) ids or a dict of them): a list of dicts, units in the keys (energy_J per "
           "cycle, J; peak_dc_power_W, W; shift_energy_J, J; mass_kg, kg; price_EUR, EUR; "
           "*_utilisation_percent, %).")
      .def("check", &checkCandidates, py::arg("candidates"),
           "Raises ValueError for the first candidate evaluate would refuse; evaluates none.")
      .def_property_readonly(
          "actuators", [](const Problem& self) { return actuatorNameList(*self.setup); },
          "The actuators' names, in the machine's order.")
      .def_property_readonly(
          "payload_kg", [](const Problem& self) { return self.setup->problem.payload_kg; },
          "The payload the checks are made at, kg.")
      .def_property_readonly(
          "warnings", [](const Problem& self) { return textList(self.setup->warnings); },
          "The motion's warnings, one line each, as the CLI prints them after 'warning: '.");
}

}  // namespace hdmm::python
