// The layering README's Layout section states, checked on the source tree's #include lines: a
// file that includes across a line it may not cross fails here with its name and line, so the
// folders keep meaning what the map says.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "tests/support/TestData.h"

namespace lps {
namespace {

struct Include {
  std::string file;  // relative to the source tree, e.g. "widgets/review/ReviewDock.cpp"
  int line = 0;
  std::string target;  // what it names: "widgets/studio/MainWindow.h", "torch/torch.h"
};

// The #include "..." and #include <...> lines of one file: line number and the name included.
std::vector<std::pair<int, std::string>> includeLines(const std::filesystem::path& path) {
  static const std::regex include_line(R"(^\s*#\s*include\s*["<]([^">]+)[">])");
  std::vector<std::pair<int, std::string>> lines;
  std::ifstream in(path);
  std::string text;
  for (int number = 1; std::getline(in, text); ++number) {
    std::smatch match;
    if (std::regex_search(text, match, include_line)) lines.emplace_back(number, match[1].str());
  }
  return lines;
}

// Every include of the .h and .cpp files under `folder`.
std::vector<Include> includesUnder(const std::string& folder) {
  namespace fs = std::filesystem;
  const fs::path root = test::sourcePath("");
  std::vector<Include> found;
  for (const auto& entry : fs::recursive_directory_iterator(root / folder)) {
    const std::string ext = entry.path().extension().string();
    if (!entry.is_regular_file() || (ext != ".h" && ext != ".cpp")) continue;
    const std::string file = fs::relative(entry.path(), root).string();
    for (const auto& [line, target] : includeLines(entry.path())) {
      found.push_back({file, line, target});
    }
  }
  return found;
}

bool startsWith(const std::string& text, const std::string& prefix) {
  return text.compare(0, prefix.size(), prefix) == 0;
}

// The project folder a path lies in: "model", "inference", "widgets/review", "app/studio"; empty
// for a system or library header.
std::string folderOf(const std::string& path) {
  for (const char* top : {"model/", "inference/"}) {
    if (startsWith(path, top)) return std::string(top, std::string(top).size() - 1);
  }
  for (const char* top : {"widgets/", "app/"}) {
    if (!startsWith(path, top)) continue;
    const std::size_t slash = path.find('/', std::string(top).size());
    return slash == std::string::npos ? std::string(top, std::string(top).size() - 1)
                                      : path.substr(0, slash);
  }
  return std::string();
}

std::string describe(const Include& include) {
  return include.file + ":" + std::to_string(include.line) + " includes " + include.target;
}

// Fails for every include of a project folder outside `allowed` from a file under `folder`.
void expectOnlyIncludes(const std::string& folder, const std::set<std::string>& allowed) {
  const std::vector<Include> includes = includesUnder(folder);
  ASSERT_FALSE(includes.empty()) << folder << " has no includes: wrong source path?";
  for (const Include& include : includes) {
    const std::string target = folderOf(include.target);
    if (target.empty() || target == folderOf(include.file)) continue;
    EXPECT_TRUE(allowed.count(target)) << describe(include);
  }
}

const std::set<std::string> kWidgetBase = {
    "widgets/actions",   "widgets/classes",   "widgets/cloudview", "widgets/loading",
    "widgets/navigator", "widgets/rangeview", "widgets/selection", "widgets/window"};

TEST(IncludeLayering, ModelIncludesOnlyModel) { expectOnlyIncludes("model", {}); }

TEST(IncludeLayering, InferenceIncludesModelAndItself) {
  expectOnlyIncludes("inference", {"model"});
}

// The views, docks and window pieces every feature uses know no other widget folder.
TEST(IncludeLayering, WidgetBaseFoldersIncludeNoOtherWidgetFolder) {
  for (const std::string& folder : kWidgetBase) {
    SCOPED_TRACE(folder);
    expectOnlyIncludes(folder, {"model"});
  }
}

// The features see the main window as a StudioHost (widgets/window): none includes
// widgets/studio, and the failure review and the curation do not include each other.
TEST(IncludeLayering, FeaturesDoNotKnowTheMainWindow) {
  std::set<std::string> below_studio = kWidgetBase;
  below_studio.insert({"model", "inference", "widgets/editing"});
  for (const char* feature : {"widgets/editing", "widgets/review", "widgets/curation",
                              "widgets/prelabel", "widgets/assist", "widgets/workflow"}) {
    SCOPED_TRACE(feature);
    expectOnlyIncludes(feature, below_studio);
  }
  // The aggregated window reuses click-to-segment's selection and the project's scan locks.
  std::set<std::string> aggregation = below_studio;
  aggregation.insert({"widgets/assist", "widgets/workflow"});
  expectOnlyIncludes("widgets/aggregation", aggregation);
}

// The window lays out views and docks and installs the editing session; the other features are
// installed by app/studio.
TEST(IncludeLayering, TheMainWindowIncludesNoFeature) {
  std::set<std::string> allowed = kWidgetBase;
  allowed.insert({"model", "widgets/editing"});
  expectOnlyIncludes("widgets/studio", allowed);
}

bool isTorchHeader(const std::string& target) {
  return startsWith(target, "torch/") || startsWith(target, "ATen/") || startsWith(target, "c10/");
}

// Whether `header` or any project header it includes, directly or not, includes LibTorch.
// (A name that is no file of the tree, such as a system header, reads as no includes.)
bool reachesTorch(const std::string& header, std::set<std::string>& seen) {
  if (!seen.insert(header).second) return false;
  for (const auto& include : includeLines(test::sourcePath(header))) {
    const std::string& target = include.second;
    if (isTorchHeader(target)) return true;
    if (!folderOf(target).empty() && reachesTorch(target, seen)) return true;
  }
  return false;
}

// LibTorch is private to lps_inference: nothing outside inference/ includes it, not even through
// the inference headers it uses (the facades).
TEST(IncludeLayering, TorchStaysInsideInference) {
  for (const char* folder : {"model", "widgets", "app"}) {
    for (const Include& include : includesUnder(folder)) {
      EXPECT_FALSE(isTorchHeader(include.target)) << describe(include);
      std::set<std::string> seen;
      if (startsWith(include.target, "inference/")) {
        EXPECT_FALSE(reachesTorch(include.target, seen))
            << describe(include) << ", which reaches torch";
      }
    }
  }
}

// Of inference/, the widgets see only the predictor's facade and its thread setting, in
// pre-labelling (built only with LPS_WITH_INFERENCE).
TEST(IncludeLayering, WidgetsSeeOnlyThePredictorOfInference) {
  for (const Include& include : includesUnder("widgets")) {
    if (!startsWith(include.target, "inference/")) continue;
    EXPECT_TRUE(startsWith(include.file, "widgets/prelabel/")) << describe(include);
    EXPECT_TRUE(include.target == "inference/Predictor.h" ||
                include.target == "inference/TorchThreads.h")
        << describe(include);
  }
}

// "model/annotation" for "model/annotation/AnnotationDocument.h": the concept folder below a
// top-level folder; empty for a file at the top or outside the tree.
std::string conceptFolderOf(const std::string& path) {
  const std::size_t first = path.find('/');
  if (first == std::string::npos) return std::string();
  const std::size_t second = path.find('/', first + 1);
  return second == std::string::npos ? std::string() : path.substr(0, second);
}

// A cycle of folders in `edges` (each folder -> the folders its files include), as "a -> b ->
// a"; empty when there is none.
std::string findCycle(const std::map<std::string, std::map<std::string, std::string>>& edges) {
  std::map<std::string, int> state;  // 1: on the current path, 2: done
  std::vector<std::string> path;
  std::function<std::string(const std::string&)> visit = [&](const std::string& folder) {
    state[folder] = 1;
    path.push_back(folder);
    const auto out = edges.find(folder);
    if (out != edges.end()) {
      for (const auto& [target, example] : out->second) {
        if (state[target] == 1) {
          std::string cycle;
          for (auto it = std::find(path.begin(), path.end(), target); it != path.end(); ++it) {
            cycle += *it + " -> ";
          }
          return cycle + target + " (e.g. " + example + ")";
        }
        if (state[target] == 0) {
          const std::string found = visit(target);
          if (!found.empty()) return found;
        }
      }
    }
    path.pop_back();
    state[folder] = 2;
    return std::string();
  };
  for (const auto& entry : edges) {
    if (state[entry.first] == 0) {
      const std::string found = visit(entry.first);
      if (!found.empty()) return found;
    }
  }
  return std::string();
}

// The concept folders of model/ and of widgets/ form layers: no two of them include each other,
// directly or through others.
TEST(IncludeLayering, ConceptFoldersIncludeEachOtherWithoutACycle) {
  for (const char* top : {"model", "widgets"}) {
    std::map<std::string, std::map<std::string, std::string>> edges;
    for (const Include& include : includesUnder(top)) {
      const std::string from = conceptFolderOf(include.file);
      const std::string to = conceptFolderOf(include.target);
      if (from.empty() || to.empty() || from == to || !startsWith(to, std::string(top) + "/")) {
        continue;
      }
      edges[from].emplace(to, describe(include));
    }
    EXPECT_EQ(findCycle(edges), "") << top;
  }
  // The search itself, on a hand-made graph with one cycle and one without.
  EXPECT_EQ(findCycle({{"a", {{"b", "x"}}}, {"b", {{"c", "y"}}}, {"c", {{"a", "z"}}}}),
            "a -> b -> c -> a (e.g. z)");
  EXPECT_EQ(findCycle({{"a", {{"b", "x"}, {"c", "x"}}}, {"b", {{"c", "y"}}}}), "");
}

// One file's includes, known by hand, so that the rules above cannot pass because nothing was
// read.
TEST(IncludeLayering, ReadsTheIncludesOfAKnownFile) {
  bool found = false;
  for (const Include& include : includesUnder("widgets/studio")) {
    if (include.file == "widgets/studio/MainWindow.cpp" &&
        include.target == "widgets/studio/MainWindow.h" && include.line == 1) {
      found = true;
    }
  }
  EXPECT_TRUE(found);
  EXPECT_EQ(folderOf("widgets/review/ReviewDock.h"), "widgets/review");
  EXPECT_EQ(folderOf("model/core/Result.h"), "model");
  EXPECT_EQ(folderOf("QMainWindow"), "");
}

}  // namespace
}  // namespace lps
