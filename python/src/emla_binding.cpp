// hdmm.emla: the run of the CLI's `hdmm emla` (io/emla_run.hpp), with the GIL released while
// it computes, and every actuator's series as numpy views of the results.
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "hdmm/io/config_document.hpp"
#include "hdmm/io/emla_csv.hpp"
#include "hdmm/io/emla_run.hpp"
#include "hdmm/io/study_run.hpp"

namespace hdmm::python {
namespace {

using io::ConfigDocument;

struct EmlaRunData {
  io::StudyInputs inputs;
  io::EmlaRun run;
  std::vector<std::string> warnings;  // the motion's
};

struct Emla {
  std::shared_ptr<const EmlaRunData> data;
};

Emla runEmlaBinding(const ConfigDocument& config, std::optional<double> payload_kg,
                    bool regeneration_to_battery) {
  if (payload_kg && !(*payload_kg >= 0 && std::isfinite(*payload_kg)))
    throw py::value_error("payload_kg: got " + shownInMessage(*payload_kg) +
                          ", expected a mass >= 0 kg");
  const ConfigDocument doc = config;  // a copy: the caller's may change while this runs
  auto data = std::make_shared<EmlaRunData>();
  {
    py::gil_scoped_release release;
    data->inputs = doc.load({.trajectory = true, .emla = true}, &checkPythonSignals);
    const IkResult motion = io::solveStudyMotion(
        doc.name(), data->inputs, [&](const std::string& w) { data->warnings.push_back(w); });
    checkPythonSignals();
    data->run =
        io::runEmla(data->inputs, motion, payload_kg.value_or(data->inputs.model.payload_mass_kg),
                    regeneration_to_battery);
  }
  return Emla{std::move(data)};
}

// One actuator's columns of the CLI's emla_<actuator>.csv, by the same names, in its order.
py::dict actuatorColumns(const Emla& self, std::size_t a) {
  const io::EmlaRun& run = self.data->run;
  const std::shared_ptr<const void> owner = self.data;
  const std::size_t rows = run.t_s.size();
  const auto column = [&](const std::vector<double>& v) {
    return view(owner, rows ? v.data() : nullptr, rows, sizeof(double));
  };
  const std::vector<emla::EmlaSample<double>>& s = run.series[a];
  py::dict out;
  out["t_s"] = column(run.t_s);
  out["force_N"] = column(run.force_N[a]);
  out["speed_m_s"] = column(run.speed_m_s[a]);
  for (const io::EmlaSampleColumn& c : io::kEmlaSampleColumns)
    out[c.name] = view(owner, rows ? &(s.front().*c.field) : nullptr, rows, sizeof(s.front()));
  py::array_t<bool> weakening(static_cast<py::ssize_t>(rows));
  auto w = weakening.mutable_unchecked<1>();
  py::list envelope;
  for (std::size_t k = 0; k < rows; ++k) {
    w(static_cast<py::ssize_t>(k)) = s[k].regime == emla::CurrentRegime::FieldWeakening;
    envelope.append(pyText(io::envelopeReasons(s[k].flags)));
  }
  weakening.attr("setflags")(py::arg("write") = false);
  out["field_weakening"] = weakening;
  py::array reasons = py::module_::import("numpy").attr("array")(envelope, py::arg("dtype") = "U");
  reasons.attr("setflags")(py::arg("write") = false);
  out["envelope"] = reasons;
  return out;
}

}  // namespace

void bindEmla(py::module_& m) {
  py::class_<Emla>(m, "Emla",
                   "The results of hdmm.emla: .series (per actuator, the columns of the CLI's "
                   "emla_<actuator>.csv as numpy arrays).")
      .def_property_readonly(
          "series",
          [](const Emla& self) {
            py::dict out;
            const Model& model = self.data->inputs.model;
            for (std::size_t a = 0; a < model.actuators.size(); ++a)
              out[pyText(model.actuators[a].name)] = actuatorColumns(self, a);
            return out;
          },
          "A dict from actuator names to dicts from the column names of emla_<actuator>.csv "
          "(units in them) to read-only numpy arrays: views of the results, but "
          "field_weakening (bool) and envelope (str: the limits crossed, '|'-separated, '' "
          "inside the envelope).")
      .def_property_readonly(
          "actuators",
          [](const Emla& self) {
            py::list names;
            for (const Actuator& a : self.data->inputs.model.actuators)
              names.append(pyText(a.name));
            return names;
          },
          "The actuators' names, in the machine's order (the keys of .series).")
      .def_property_readonly(
          "payload_kg", [](const Emla& self) { return self.data->run.payload_kg; },
          "The payload, kg.")
      .def_property_readonly(
          "warnings",
          [](const Emla& self) {
            py::list out;
            for (const std::string& w : self.data->warnings) out.append(pyText(w));
            return out;
          },
          "The motion's warnings, one line each, as the CLI prints them after 'warning: '.");
  m.def("emla", &runEmlaBinding, py::arg("config"), py::kw_only(),
        py::arg("payload_kg") = py::none(), py::arg("regeneration_to_battery") = true,
        "Every actuator's EMLA along the config's motion at payload_kg (kg; default: the "
        "machine's payload), as `hdmm emla` computes it; regeneration_to_battery=False sends "
        "regenerated power to a brake resistor (the CLI's --no-regeneration). Raises "
        "ConfigError as the CLI does.");
}

}  // namespace hdmm::python
