#pragma once
// The grid of control-parameter values the search tries (REFERENCE.md section 7), and the
// params file that stores one setting. Both are YAML keyed by the ControlParameters field
// names: a grid maps each name to a value or a list, a params file each name to one value.
// Names a file leaves out take the built-in grid's values (or the defaults, for params).

#include <string>
#include <utility>
#include <vector>

#include "inference/ControlParameters.h"
#include "model/core/Result.h"

namespace lps::inference {

struct ControlGrid {
  // One axis per parameter in controlParameterFields() order.
  std::vector<std::pair<std::string, std::vector<double>>> axes;

  // Every combination; the first axis varies slowest, so all settings sharing instance-head
  // parameters are adjacent.
  std::vector<ControlParameters> points() const;
  std::size_t size() const;
  const std::vector<double>* axis(const std::string& name) const;
};

// Searched: c_t {0.5, 0.6, 0.7}, o_t {0.5, 0.6}, min_sa {64, 128, 256}, softmax {0, 0.5, 0.7,
// 0.9}, RCNN score {0.05, 0.3}, RPN proposals {500, 1000}; the rest at their defaults.
ControlGrid defaultControlGrid();

Result<ControlGrid> parseControlGrid(const std::string& yaml_text, const std::string& origin);
Result<ControlGrid> loadControlGrid(const std::string& path);

std::string controlParametersYaml(const ControlParameters& controls);
Result<ControlParameters> parseControlParameters(const std::string& yaml_text,
                                                 const std::string& origin);
Result<ControlParameters> loadControlParameters(const std::string& path);
Status writeControlParameters(const std::string& path, const ControlParameters& controls);

}  // namespace lps::inference
