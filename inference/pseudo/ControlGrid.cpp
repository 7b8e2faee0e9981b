#include "inference/pseudo/ControlGrid.h"

#include <yaml-cpp/yaml.h>

#include <iomanip>
#include <sstream>
#include <string>

#include "inference/pseudo/ControlParameterTable.h"
#include "model/io/AtomicFile.h"

namespace lps::inference {
namespace {

Result<double> scalarValue(const YAML::Node& node, const ControlParameterField& field,
                           const std::string& origin) {
  double v = 0;
  try {
    v = node.as<double>();
  } catch (const YAML::Exception&) {
    return badInput(origin + ": " + field.name + ": '" + node.Scalar() + "' is not a number");
  }
  const std::string why = checkControlValue(field, v);
  if (!why.empty()) return badInput(origin + ": " + field.name + " " + why);
  return v;
}

Result<YAML::Node> parseMapping(const std::string& text, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    return badInput(origin + ": not valid YAML: " + e.msg);
  }
  if (root.IsNull()) return YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) return badInput(origin + ": expected a mapping of parameter names");
  for (const auto& item : root) {
    const std::string name = item.first.as<std::string>();
    if (!findControlParameter(name)) {
      return badInput(origin + ": unknown control parameter '" + name + "'");
    }
  }
  return root;
}

std::string formatValue(const ControlParameterField& field, double v) {
  std::ostringstream s;
  if (field.integer) {
    s << static_cast<long long>(v);
    return s.str();
  }
  // Shortest form that reads back as the same double.
  for (int digits = 6; digits <= 17; ++digits) {
    s.str("");
    s << std::setprecision(digits) << v;
    if (std::stod(s.str()) == v) break;
  }
  return s.str();
}

}  // namespace

std::vector<ControlParameters> ControlGrid::points() const {
  std::vector<ControlParameters> out{ControlParameters()};
  for (const auto& [name, values] : axes) {
    const ControlParameterField* field = findControlParameter(name);
    std::vector<ControlParameters> next;
    next.reserve(out.size() * values.size());
    for (const ControlParameters& base : out) {
      for (double v : values) {
        ControlParameters c = base;
        field->set(c, v);
        next.push_back(c);
      }
    }
    out = std::move(next);
  }
  return out;
}

std::size_t ControlGrid::size() const {
  std::size_t n = 1;
  for (const auto& axis : axes) n *= axis.second.size();
  return n;
}

const std::vector<double>* ControlGrid::axis(const std::string& name) const {
  for (const auto& a : axes) {
    if (a.first == name) return &a.second;
  }
  return nullptr;
}

ControlGrid defaultControlGrid() {
  const std::vector<std::pair<std::string, std::vector<double>>> searched = {
      {"rpn_proposals", {500, 1000}},
      {"rcnn_score_threshold", {0.05, 0.3}},
      {"confidence_threshold", {0.5, 0.6, 0.7}},
      {"overlap_threshold", {0.5, 0.6}},
      {"min_stuff_area", {64, 128, 256}},
      {"softmax_threshold", {0.0, 0.5, 0.7, 0.9}}};
  const ControlParameters defaults;
  ControlGrid grid;
  for (const auto& field : controlParameterFields()) {
    std::vector<double> values{field.get(defaults)};
    for (const auto& [name, list] : searched) {
      if (name == field.name) values = list;
    }
    grid.axes.emplace_back(field.name, values);
  }
  return grid;
}

Result<ControlGrid> parseControlGrid(const std::string& text, const std::string& origin) {
  auto root = parseMapping(text, origin);
  if (!root) return root.error();
  ControlGrid grid = defaultControlGrid();
  for (auto& [name, values] : grid.axes) {
    const YAML::Node node = (*root)[name];
    if (!node) continue;
    const ControlParameterField& field = *findControlParameter(name);
    values.clear();
    if (node.IsSequence()) {
      for (const auto& item : node) {
        auto v = scalarValue(item, field, origin);
        if (!v) return v.error();
        values.push_back(*v);
      }
    } else if (node.IsScalar()) {
      auto v = scalarValue(node, field, origin);
      if (!v) return v.error();
      values.push_back(*v);
    }
    if (values.empty()) return badInput(origin + ": " + name + " has no values");
  }
  return grid;
}

Result<ControlGrid> loadControlGrid(const std::string& path) {
  auto text = readWholeFile(path);
  if (!text) return text.error();
  return parseControlGrid(*text, path);
}

std::string controlParametersYaml(const ControlParameters& controls) {
  std::ostringstream s;
  s << "# Control parameters of the pseudo-label generator (lps pseudo)\n";
  for (const auto& field : controlParameterFields()) {
    s << field.name << ": " << formatValue(field, field.get(controls)) << "\n";
  }
  return s.str();
}

Result<ControlParameters> parseControlParameters(const std::string& text,
                                                 const std::string& origin) {
  auto root = parseMapping(text, origin);
  if (!root) return root.error();
  ControlParameters controls;
  for (const auto& field : controlParameterFields()) {
    const YAML::Node node = (*root)[field.name];
    if (!node) continue;
    if (!node.IsScalar()) return badInput(origin + ": " + field.name + " must be one value");
    auto v = scalarValue(node, field, origin);
    if (!v) return v.error();
    field.set(controls, *v);
  }
  return controls;
}

Result<ControlParameters> loadControlParameters(const std::string& path) {
  auto text = readWholeFile(path);
  if (!text) return text.error();
  return parseControlParameters(*text, path);
}

Status writeControlParameters(const std::string& path, const ControlParameters& controls) {
  const std::string text = controlParametersYaml(controls);
  return writeFileAtomically(path, text.data(), text.size());
}

}  // namespace lps::inference
