#include "model/metrics/PanopticScores.h"

#include <algorithm>

#include "model/metrics/ReferenceMean.h"

namespace lps {
namespace {

constexpr double kEps = 1e-15;  // eval_np.py's floor on denominators

// evaluate_panoptic.py averages the SemanticKITTI classes in these name orders (not in learning
// id order); summing in the same order keeps the means identical to the last bit.
const std::vector<std::string>& scriptThingOrder() {
  static const std::vector<std::string> names = {"car",        "truck",         "bicycle",
                                                 "motorcycle", "other-vehicle", "person",
                                                 "bicyclist",  "motorcyclist"};
  return names;
}
const std::vector<std::string>& scriptStuffOrder() {
  static const std::vector<std::string> names = {
      "road",  "sidewalk", "parking", "other-ground", "building",    "vegetation",
      "trunk", "terrain",  "fence",   "pole",         "traffic-sign"};
  return names;
}

// `ids` in the script's name order, or empty when the classes are not exactly those names.
std::vector<int> inScriptOrder(const std::vector<int>& ids, const LabelSchema& schema,
                               const std::vector<std::string>& script_names) {
  std::vector<int> ordered;
  if (ids.size() != script_names.size()) return ordered;
  for (const std::string& name : script_names) {
    for (int id : ids) {
      if (schema.learningName(id) == name) ordered.push_back(id);
    }
  }
  if (ordered.size() != ids.size()) ordered.clear();
  return ordered;
}

double meanOf(const std::vector<ClassScores>& classes, const std::vector<int>& ids,
              double ClassScores::*field) {
  std::vector<double> values;
  for (int id : ids) {
    for (const ClassScores& c : classes) {
      if (c.learning_id == id) values.push_back(c.*field);
    }
  }
  return numpyMean(values);
}

}  // namespace

const ClassScores* PanopticScores::find(const std::string& name) const& {
  for (const ClassScores& c : classes) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

const ClassScores* PanopticScores::find(int learning_id) const& {
  for (const ClassScores& c : classes) {
    if (c.learning_id == learning_id) return &c;
  }
  return nullptr;
}

ClassScores classScores(const PanopticCounts& counts, const LabelSchema& schema, int c) {
  ClassScores s;
  s.learning_id = c;
  s.name = schema.learningName(c);
  s.thing = schema.isThing(c);
  if (c < 0 || c >= counts.num_classes) return s;
  s.tp = counts.tp[c];
  s.fp = counts.fp[c];
  s.fn = counts.fn[c];
  const double tp = static_cast<double>(s.tp);
  const double fp = static_cast<double>(s.fp);
  const double fn = static_cast<double>(s.fn);
  s.sq = counts.tpIouSum(c) / std::max(tp, kEps);
  s.rq = tp / std::max(tp + 0.5 * fp + 0.5 * fn, kEps);
  s.pq = s.sq * s.rq;
  const double sem_tp = static_cast<double>(counts.semanticTp(c));
  const double sem_union = sem_tp + static_cast<double>(counts.semanticFp(c)) +
                           static_cast<double>(counts.semanticFn(c));
  s.iou = sem_tp / std::max(sem_union, kEps);
  s.present = sem_union > 0.0;
  return s;
}

PanopticScores panopticScores(const PanopticCounts& counts, const LabelSchema& schema) {
  PanopticScores out;
  out.scans = counts.scans;
  // SemanticKITTI classes are averaged in evaluate_panoptic.py's order, any other schema in
  // learning id order (as eval_np.py does).
  const std::vector<int> evaluated = schema.evaluatedClasses();
  std::vector<int> things = inScriptOrder(schema.thingClasses(), schema, scriptThingOrder());
  std::vector<int> stuff = inScriptOrder(schema.stuffClasses(), schema, scriptStuffOrder());
  std::vector<int> all = things;
  all.insert(all.end(), stuff.begin(), stuff.end());
  if (things.empty() || stuff.empty()) {
    things = schema.thingClasses();
    stuff = schema.stuffClasses();
    all = evaluated;
  }
  for (int c : evaluated) out.classes.push_back(classScores(counts, schema, c));
  const std::size_t k = evaluated.size();
  out.confusion.assign(k * k, 0);
  for (std::size_t pi = 0; pi < k; ++pi) {
    for (std::size_t gi = 0; gi < k; ++gi) {
      if (evaluated[pi] < counts.num_classes && evaluated[gi] < counts.num_classes) {
        out.confusion[pi * k + gi] = counts.confusionAt(evaluated[pi], evaluated[gi]);
      }
    }
  }

  out.pq = meanOf(out.classes, all, &ClassScores::pq);
  out.sq = meanOf(out.classes, all, &ClassScores::sq);
  out.rq = meanOf(out.classes, all, &ClassScores::rq);
  // The script takes mIoU from eval_np.py, which averages in learning id order.
  out.miou = meanOf(out.classes, evaluated, &ClassScores::iou);
  out.pq_things = meanOf(out.classes, things, &ClassScores::pq);
  out.sq_things = meanOf(out.classes, things, &ClassScores::sq);
  out.rq_things = meanOf(out.classes, things, &ClassScores::rq);
  out.pq_stuff = meanOf(out.classes, stuff, &ClassScores::pq);
  out.sq_stuff = meanOf(out.classes, stuff, &ClassScores::sq);
  out.rq_stuff = meanOf(out.classes, stuff, &ClassScores::rq);
  // Things first, then stuff: the order evaluate_panoptic.py builds its list in.
  std::vector<double> dagger;
  for (int c : things) dagger.push_back(out.find(c)->pq);
  for (int c : stuff) dagger.push_back(out.find(c)->iou);
  out.pq_dagger = numpyMean(dagger);
  return out;
}

}  // namespace lps
