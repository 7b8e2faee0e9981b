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

// The node of the folder graph a path belongs to: "model/annotation" for
// "model/annotation/AnnotationDocument.h" (the concept folder below a top-level folder), and a
// file at the top of one (such as "inference/ControlParameters.h") is a node of its own, so that
// a loop of folders through a top-level header counts too; empty outside the tree.
std::string conceptFolderOf(const std::string& path) {
  const std::size_t first = path.find('/');
  if (first == std::string::npos) return std::string();
  return path.substr(0, path.find('/', first + 1));
}

// Each folder -> the folders its files include -> one include that makes the edge.
using FolderGraph = std::map<std::string, std::map<std::string, std::string>>;

// A cycle of folders in `edges`, every step with the include that makes it ("a -> b
// (a/x.h:3 includes b/y.h) -> a (b/y.h:5 includes a/z.h)"); empty when there is none.
std::string findCycle(const FolderGraph& edges) {
  std::map<std::string, int> state;                       // 1: on the current path, 2: done
  std::vector<std::pair<std::string, std::string>> path;  // folder, the include that led there
  std::function<std::string(const std::string&, const std::string&)> visit =
      [&](const std::string& folder, const std::string& via) {
        state[folder] = 1;
        path.emplace_back(folder, via);
        const auto out = edges.find(folder);
        if (out != edges.end()) {
          for (const auto& [target, example] : out->second) {
            if (state[target] == 1) {
              auto step = std::find_if(path.begin(), path.end(),
                                       [&](const auto& p) { return p.first == target; });
              std::string cycle = step->first;
              for (++step; step != path.end(); ++step) {
                cycle += " -> " + step->first + " (" + step->second + ")";
              }
              return cycle + " -> " + target + " (" + example + ")";
            }
            if (state[target] == 0) {
              const std::string found = visit(target, example);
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
      const std::string found = visit(entry.first, std::string());
      if (!found.empty()) return found;
    }
  }
  return std::string();
}

// The folder graph below `top`: an edge for every include of one of its folders (or top-level
// files) from another.
FolderGraph folderGraphOf(const std::string& top) {
  FolderGraph edges;
  for (const Include& include : includesUnder(top)) {
    const std::string from = conceptFolderOf(include.file);
    const std::string to = conceptFolderOf(include.target);
    if (from.empty() || to.empty() || from == to || !startsWith(to, top + "/")) continue;
    edges[from].emplace(to, describe(include));
  }
  return edges;
}

// The concept folders of model/, inference/ and widgets/ form layers: no two of them include
// each other, directly or through others (nor through a top-level file such as
// inference/ControlParameters.h, which both detection/ and fusion/ read).
TEST(IncludeLayering, ConceptFoldersIncludeEachOtherWithoutACycle) {
  for (const char* top : {"model", "inference", "widgets"}) {
    const FolderGraph edges = folderGraphOf(top);
    EXPECT_FALSE(edges.empty()) << top << ": no includes between its folders were read";
    EXPECT_EQ(findCycle(edges), "") << top;
  }
}

// The search itself, on hand-made graphs: one with a cycle (named with every include on it),
// one without, and the nodes of top-level files.
TEST(IncludeLayering, FindsAFolderCycleAndNamesItsIncludes) {
  EXPECT_EQ(findCycle({{"a", {{"b", "x"}}}, {"b", {{"c", "y"}}}, {"c", {{"a", "z"}}}}),
            "a -> b (x) -> c (y) -> a (z)");
  EXPECT_EQ(findCycle({{"a", {{"b", "x"}, {"c", "x"}}}, {"b", {{"c", "y"}}}}), "");
  EXPECT_EQ(findCycle({{"a", {{"b", "w"}}}, {"b", {{"c", "x"}}}, {"c", {{"b", "y"}}}}),
            "b -> c (x) -> b (y)");
  EXPECT_EQ(conceptFolderOf("inference/detection/InstanceHead.h"), "inference/detection");
  EXPECT_EQ(conceptFolderOf("inference/Predictor.h"), "inference/Predictor.h");
  EXPECT_EQ(conceptFolderOf("QMainWindow"), "");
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
