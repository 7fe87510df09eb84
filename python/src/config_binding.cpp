// hdmm.Config: a study config (io::ConfigDocument) read and changed by key path from Python.
#include <yaml-cpp/yaml.h>

#include <array>
#include <charconv>
#include <cmath>
#include <optional>
#include <string>

#include "bindings.hpp"
#include "hdmm/io/config_document.hpp"

namespace hdmm::python {
namespace {

using io::ConfigDocument;
using io::ConfigValue;

// A scalar as Python reads it: quoted text is a str; plain text is a bool (true/false), an int,
// a float (as the loader reads numbers), else a str.
py::object scalarToPython(const YAML::Node& n) {
  const std::string& s = n.Scalar();
  if (n.Tag() == "!" || n.Tag() == "tag:yaml.org,2002:str") return pyText(s);
  if (s == "true" || s == "True" || s == "TRUE") return py::bool_(true);
  if (s == "false" || s == "False" || s == "FALSE") return py::bool_(false);
  long long i = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), i);
  if (ec == std::errc() && ptr == s.data() + s.size() && !s.empty()) return py::int_(i);
  double v = 0;
  if (YAML::convert<double>::decode(n, v)) return py::float_(v);
  return pyText(s);
}

py::object nodeToPython(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return py::none();
  if (n.IsSequence()) {
    py::list items;
    for (const YAML::Node& e : n) items.append(nodeToPython(e));
    return items;
  }
  if (n.IsMap()) {
    py::dict entries;
    for (const auto& kv : n)
      entries[pyText(kv.first.IsScalar() ? kv.first.Scalar() : io::YamlReader::render(kv.first))] =
          nodeToPython(kv.second);
    return entries;
  }
  return scalarToPython(n);
}

// A float's shortest text that reads back to the same double; YAML's names for the others.
std::string numberText(double x) {
  if (std::isnan(x)) return ".nan";
  if (std::isinf(x)) return x > 0 ? ".inf" : "-.inf";
  std::array<char, 32> b{};
  const auto [end, ec] = std::to_chars(b.data(), b.data() + b.size(), x);
  return std::string(b.data(), end);
}

ConfigValue valueOf(py::handle o, int depth) {
  if (depth > io::YamlReader::kMaxDepth)
    throw py::value_error("a value nested deeper than " +
                          std::to_string(io::YamlReader::kMaxDepth) + " levels");
  ConfigValue v;
  if (o.is_none()) return v;
  if (py::isinstance<py::bool_>(o)) {
    v.kind = ConfigValue::Kind::Bool;
    v.scalar = o.cast<bool>() ? "true" : "false";
  } else if (py::isinstance<py::int_>(o)) {
    v.kind = ConfigValue::Kind::Number;
    v.scalar = py::str(o).cast<std::string>();
  } else if (py::isinstance<py::float_>(o)) {
    v.kind = ConfigValue::Kind::Number;
    v.scalar = numberText(o.cast<double>());
  } else if (py::isinstance<py::str>(o)) {
    v.kind = ConfigValue::Kind::String;
    v.scalar = o.cast<std::string>();
  } else if (py::isinstance<py::dict>(o)) {
    v.kind = ConfigValue::Kind::Mapping;
    for (const auto& [key, item] : o.cast<py::dict>()) {
      if (!py::isinstance<py::str>(key))
        throw py::type_error("a config mapping's keys are strings, got " +
                             py::repr(key).cast<std::string>());
      v.entries.emplace_back(key.cast<std::string>(), valueOf(item, depth + 1));
    }
  } else if (py::isinstance<py::list>(o) || py::isinstance<py::tuple>(o)) {
    v.kind = ConfigValue::Kind::Sequence;
    for (const py::handle item : o) v.items.push_back(valueOf(item, depth + 1));
  } else if (py::hasattr(o, "tolist")) {  // numpy arrays and scalars
    return valueOf(o.attr("tolist")(), depth);
  } else {
    throw py::type_error(
        "a config value is None, a bool, a number, a str, a list, a tuple or a "
        "dict, got " +
        py::repr(py::type::of(o)).cast<std::string>());
  }
  return v;
}

py::object valueToPython(const ConfigValue& v) {
  switch (v.kind) {
    case ConfigValue::Kind::Null:
      return py::none();
    case ConfigValue::Kind::Bool:
      return py::bool_(v.scalar == "true");
    case ConfigValue::Kind::Number: {
      YAML::Node n(v.scalar);
      return scalarToPython(n);
    }
    case ConfigValue::Kind::String:
      return pyText(v.scalar);
    case ConfigValue::Kind::Sequence: {
      py::list items;
      for (const ConfigValue& i : v.items) items.append(valueToPython(i));
      return items;
    }
    case ConfigValue::Kind::Mapping: {
      py::dict entries;
      for (const auto& [key, i] : v.entries) entries[pyText(key)] = valueToPython(i);
      return entries;
    }
  }
  return py::none();
}

std::string pathText(const py::handle& path) {
  return py::module_::import("os").attr("fspath")(path).cast<std::string>();
}

// Relative file names in a config given as text: against base_dir, else the current folder
// at the time the config is made.
std::string baseDir(const py::object& base_dir) {
  if (!base_dir.is_none()) return pathText(base_dir);
  return py::module_::import("os").attr("getcwd")().cast<std::string>();
}

io::StudySections sections(bool trajectory, bool emla) {
  return io::StudySections{.trajectory = trajectory, .emla = emla};
}

py::object getValue(const ConfigDocument& doc, const std::string& key_path) {
  const std::optional<YAML::Node> node = doc.at(key_path);
  if (!node)
    throw py::key_error(key_path +
                        ": not in the config (a key left out takes its default: "
                        "docs/config.md)");
  return nodeToPython(*node);
}

void setValue(ConfigDocument& doc, const std::string& key_path, const py::handle& value) {
  // Validated with the GIL held: the document changes, and a change takes milliseconds.
  doc.set(key_path, valueOf(value, 0));
}

// A change as plain data for pickling, lossless (a number keeps its text): (kind, scalar,
// items, entries), kind the index of ConfigValue::Kind.
py::tuple valueState(const ConfigValue& v) {
  py::list items, entries;
  for (const ConfigValue& i : v.items) items.append(valueState(i));
  for (const auto& [key, i] : v.entries) entries.append(py::make_tuple(pyText(key), valueState(i)));
  return py::make_tuple(static_cast<int>(v.kind), pyText(v.scalar), items, entries);
}

ConfigValue valueFromState(const py::handle& state, int depth) {
  if (depth > io::YamlReader::kMaxDepth) throw py::value_error("a pickled config nested too deep");
  const auto t = state.cast<py::tuple>();
  if (t.size() != 4)
    throw py::value_error("a pickled config change is (kind, scalar, items, entries)");
  const int kind = t[0].cast<int>();
  if (kind < 0 || kind > static_cast<int>(ConfigValue::Kind::Mapping))
    throw py::value_error("a pickled config change of an unknown kind");
  ConfigValue v;
  v.kind = static_cast<ConfigValue::Kind>(kind);
  v.scalar = t[1].cast<std::string>();
  for (const py::handle i : t[2].cast<py::list>()) v.items.push_back(valueFromState(i, depth + 1));
  for (const py::handle e : t[3].cast<py::list>()) {
    const auto kv = e.cast<py::tuple>();
    v.entries.emplace_back(kv[0].cast<std::string>(), valueFromState(kv[1], depth + 1));
  }
  return v;
}

// Pickled as what it holds: the text, name, base_dir, sections and the changes; unpickled by
// loading the text and replaying the changes (each prefix of them was valid when it was made).
py::tuple configState(const ConfigDocument& doc) {
  py::list changes;
  for (const auto& [key, value] : doc.changes())
    changes.append(py::make_tuple(pyText(key), valueState(value)));
  return py::make_tuple(pyText(doc.text()), pyText(doc.name()), pyText(doc.baseDir()),
                        doc.sections().trajectory, doc.sections().emla, changes);
}

ConfigDocument configFromState(const py::tuple& t) {
  if (t.size() != 6)
    throw py::value_error(
        "a pickled hdmm.Config is (yaml, name, base_dir, trajectory, emla, "
        "changes)");
  std::string text = t[0].cast<std::string>(), name = t[1].cast<std::string>(),
              dir = t[2].cast<std::string>();
  const io::StudySections s = sections(t[3].cast<bool>(), t[4].cast<bool>());
  std::vector<std::pair<std::string, ConfigValue>> changes;
  for (const py::handle c : t[5].cast<py::list>()) {
    const auto kv = c.cast<py::tuple>();
    changes.emplace_back(kv[0].cast<std::string>(), valueFromState(kv[1], 0));
  }
  py::gil_scoped_release release;
  ConfigDocument doc =
      ConfigDocument::fromText(std::move(text), std::move(name), std::move(dir), s);
  for (auto& [key, value] : changes) doc.set(key, std::move(value));
  return doc;
}

constexpr const char* kConfigDoc = R"(A study config, validated by the loader of the hdmm CLI.

Every value is in SI units, its unit in its key's name (lead_m: metres; docs/config.md). Make
one with Config.from_file, Config.from_yaml or Config.from_dict; read a value with
get(key_path) or cfg[key_path], change it with set(key_path, value) or cfg[key_path] = value.
Key paths are the ones error messages print: "emla.actuators.lift.screw.lead_m",
"machine.bodies[2].inertials[0].mass_kg". Every change is validated at once: a bad value raises
hdmm.ConfigError with the CLI's one-line message and leaves the config unchanged.

trajectory and emla (keyword arguments of the constructors): validate those sections too
(hdmm.study needs both, hdmm.kinematics the trajectory).)";

}  // namespace

void bindConfig(py::module_& m) {
  py::class_<ConfigDocument>(m, "Config", kConfigDoc)
      .def_static(
          "from_file",
          [](const py::object& path, bool trajectory, bool emla) {
            const std::string file = pathText(path);
            py::gil_scoped_release release;
            return ConfigDocument::fromFile(file, sections(trajectory, emla));
          },
          py::arg("path"), py::kw_only(), py::arg("trajectory") = true, py::arg("emla") = true,
          "A config file (YAML), read once; relative file names in it are relative to its "
          "folder. Raises ConfigError as `hdmm run` does.")
      .def_static(
          "from_yaml",
          [](const std::string& text, const py::object& base_dir, const std::string& name,
             bool trajectory, bool emla) {
            const std::string dir = baseDir(base_dir);
            py::gil_scoped_release release;
            return ConfigDocument::fromText(text, name, dir, sections(trajectory, emla));
          },
          py::arg("text"), py::kw_only(), py::arg("base_dir") = py::none(),
          py::arg("name") = "<yaml>", py::arg("trajectory") = true, py::arg("emla") = true,
          "A config given as YAML text. name stands for its file in messages and summaries; "
          "relative file names in it (trajectory.file) are relative to base_dir (default: the "
          "current folder).")
      .def_static(
          "from_dict",
          [](const py::dict& d, const py::object& base_dir, const std::string& name,
             bool trajectory, bool emla) {
            // JSON is YAML: the dict's text, one key per line, so that messages give lines.
            const py::cpp_function plain([](const py::handle& o) -> py::object {
              if (py::hasattr(o, "tolist")) return o.attr("tolist")();
              throw py::type_error("cannot put " + py::repr(py::type::of(o)).cast<std::string>() +
                                   " into a config");
            });
            const std::string text =
                py::module_::import("json")
                    .attr("dumps")(d, py::arg("indent") = 1, py::arg("default") = plain)
                    .cast<std::string>();
            const std::string dir = baseDir(base_dir);
            py::gil_scoped_release release;
            return ConfigDocument::fromText(text, name, dir, sections(trajectory, emla));
          },
          py::arg("d"), py::kw_only(), py::arg("base_dir") = py::none(), py::arg("name") = "<dict>",
          py::arg("trajectory") = true, py::arg("emla") = true,
          "A config given as a dict (as a YAML file would give it: nested dicts, lists, "
          "numbers, str); held as its JSON text (.yaml), which messages give lines of.")
      .def("get", &getValue, py::arg("key_path"),
           "The value at key_path, in the SI unit its key names (a dict for a mapping, a list "
           "for a sequence); KeyError if the config does not write it. '' gives the whole "
           "config.")
      .def("set", &setValue, py::arg("key_path"), py::arg("value"),
           "Puts value (in the SI unit its key names) at key_path (making mappings for missing "
           "keys on the way) and validates the config at once: ConfigError, naming the key, "
           "leaves it unchanged.")
      .def("__getitem__", &getValue)
      .def("__setitem__", &setValue)
      .def(
          "to_dict", [](const ConfigDocument& doc) { return getValue(doc, ""); },
          "The whole config, with every change, as a dict.")
      .def(
          "copy", [](const ConfigDocument& doc) { return ConfigDocument(doc); },
          "An independent copy (changes to one do not change the other).")
      .def("__copy__", [](const ConfigDocument& doc) { return ConfigDocument(doc); })
      .def("__deepcopy__",
           [](const ConfigDocument& doc, const py::object&) { return ConfigDocument(doc); })
      .def_property_readonly(
          "name", [](const ConfigDocument& doc) { return pyText(doc.name()); },
          "The file it was read from, or the name given.")
      .def_property_readonly(
          "base_dir", [](const ConfigDocument& doc) { return pyText(doc.baseDir()); },
          "Where relative file names are resolved ('': the folder of the file).")
      .def_property_readonly(
          "yaml", [](const ConfigDocument& doc) { return pyText(doc.text()); },
          "The text it was made from (the changes are in .changes).")
      .def_property_readonly(
          "sections",
          [](const ConfigDocument& doc) {
            return py::dict(py::arg("trajectory") = doc.sections().trajectory,
                            py::arg("emla") = doc.sections().emla);
          },
          "The sections validated besides the machine: {'trajectory': bool, 'emla': bool}.")
      .def_property_readonly(
          "changes",
          [](const ConfigDocument& doc) {
            py::list out;
            for (const auto& [key, value] : doc.changes())
              out.append(py::make_tuple(pyText(key), valueToPython(value)));
            return out;
          },
          "The changes made by set(), in order: (key_path, value).")
      .def(py::pickle(&configState, &configFromState))
      .def("__repr__", [](const ConfigDocument& doc) {
        const std::size_t n = doc.changes().size();
        return "hdmm.Config(" + py::repr(pyText(doc.name())).cast<std::string>() + ", " +
               std::to_string(n) + (n == 1 ? " change)" : " changes)");
      });
}

}  // namespace hdmm::python
