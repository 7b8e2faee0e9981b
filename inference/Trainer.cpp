#include "inference/Trainer.h"

#include <torch/torch.h>

#include <chrono>
#include <filesystem>
#include <iostream>

#include "inference/EfficientLps.h"
#include "inference/Predictor.h"
#include "inference/TorchThreads.h"
#include "inference/losses/FusedGroundTruthProbabilities.h"
#include "inference/losses/InstanceLosses.h"
#include "inference/losses/PeripheryLoss.h"
#include "inference/losses/SemanticLosses.h"
#include "inference/training/Checkpoint.h"
#include "inference/training/HeldOutScans.h"
#include "inference/training/LearningRateSchedule.h"
#include "inference/training/SampleLoader.h"
#include "inference/training/TrainingLog.h"
#include "inference/weights/LoadedNetwork.h"
#include "inference/weights/ModuleWeightsHdf5.h"
#include "inference/weights/WeightInitialisation.h"
#include "model/metrics/PanopticEvaluator.h"

namespace lps::inference {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

Result<std::vector<ScanEntry>> labelledScans(const std::string& root,
                                             const std::vector<std::string>& sequences) {
  auto ds = SemanticKittiDataset::open(root, sequences);
  if (!ds) return ds.error();
  std::vector<ScanEntry> out;
  for (const auto& s : ds->allScans()) {
    if (s.has_labels) out.push_back(s);
  }
  if (out.empty()) return badInput(root + ": no labelled scans in the chosen sequences");
  return out;
}

std::vector<std::string> splitSequences(const LabelSchema& schema, const std::string& split) {
  std::vector<std::string> out;
  auto it = schema.splits().find(split);
  if (it == schema.splits().end()) return out;
  for (int s : it->second) out.push_back(parseSequenceList(std::to_string(s))[0]);
  return out;
}

// Inverse class frequency to the power `power`, normalised so the expected weight is 1.
torch::Tensor classWeights(const LabelSchema& schema, int num_classes) {
  std::vector<double> counts(num_classes, 0.0);
  for (const auto& [raw, share] : schema.content()) {
    const int l = schema.toLearning(raw);
    if (l > 0 && l < num_classes) counts[l] += share;
  }
  if (std::all_of(counts.begin(), counts.end(), [](double c) { return c == 0.0; })) {
    return torch::ones({num_classes}).index_put_({0}, 0.0);
  }
  auto w = torch::tensor(classWeightsFromFrequencies(counts, 0, 1e-3)).sqrt();
  const auto f = torch::tensor(std::vector<float>(counts.begin(), counts.end()));
  return w / (w * f / f.sum()).sum();
}

// What the provenance says of the real data, when there is any (empty otherwise).
std::string adaptationNote(const TrainingOptions& o) {
  if (o.pseudo_dataset.empty() && o.remission_dropout == 0) return "";
  std::string note;
  if (!o.pseudo_dataset.empty()) {
    note += "; pseudo " + o.pseudo_dataset + " (first " + std::to_string(o.pseudo_iterations) +
            " steps, then ratio " + std::to_string(o.pseudo_ratio) + "), mix " + o.mix;
    if (o.mix == "lasermix") note += " (" + std::to_string(o.mix_bands) + " bands)";
    if (o.mix != "none") note += " p " + std::to_string(o.mix_probability);
  }
  if (o.remission_dropout > 0) note += "; remission dropout " + std::to_string(o.remission_dropout);
  return note;
}

struct Run {
  Run(const TrainingOptions& options, const LabelSchema& labels, EfficientLpsConfig architecture)
      : o(options), schema(labels), config(std::move(architecture)) {}
  const TrainingOptions& o;
  const LabelSchema& schema;
  EfficientLpsConfig config;
  EfficientLps network{nullptr};
  WeightsMetadata metadata;
  torch::Tensor class_weights;
  std::vector<int> stuff;

  std::map<std::string, torch::Tensor> losses(const TrainingBatch& batch) {
    const int64_t ih = config.input_height, iw = config.input_width;
    std::map<std::string, torch::Tensor> out;
    const BackboneFeatures features = network->backbone(batch.input, batch.range);
    const auto logits = network->semanticLogits(features, ih, iw);
    if (o.semantic_loss) {
      out["semantic_log"] = weightedLogLoss(logits, batch.semantic, class_weights,
                                            WeightedLogLossOptions().ohemFraction(o.ohem_fraction));
      out["semantic_lovasz"] = lovaszSoftmax(torch::softmax(logits, 1), batch.semantic);
    }
    std::vector<GroundTruthInstances> gt;
    for (int64_t b = 0; b < batch.input.size(0); ++b) {
      gt.push_back(instancesFromPanoptic(batch.semantic[b], batch.instance[b], config.thing_classes,
                                         o.min_instance_pixels));
      gt.back().ignore = batch.occupied[b] & batch.semantic[b].eq(0);
    }
    if (o.instance_loss) {
      const InstanceLosses il =
          instanceHeadLosses(*network->instance_head, features.pyramid, gt, ih, iw);
      out["rpn_objectness"] = il.rpn_objectness;
      out["rpn_box"] = il.rpn_box;
      out["roi_class"] = il.roi_class;
      out["roi_box"] = il.roi_box;
      out["mask"] = il.mask;
    }
    if (o.refine_loss) {
      torch::Tensor refine = logits.sum() * 0.0;
      const double batch_size = static_cast<double>(gt.size());
      for (std::size_t b = 0; b < gt.size(); ++b) {
        if (gt[b].size() == 0) continue;
        std::vector<torch::Tensor> pyramid;
        for (const auto& level : features.pyramid) pyramid.push_back(level.slice(0, b, b + 1));
        const auto p = fusedGroundTruthProbabilities(*network->instance_head, pyramid, logits[b],
                                                     gt[b], config.thing_classes, stuff);
        refine = refine + peripheryLoss(p, gt[b].masks.gt(0.5), batch.range[b][0]) / batch_size;
      }
      out["refine"] = refine;
    }
    return out;
  }

  Result<std::pair<double, double>> validate(const std::vector<ScanEntry>& scans,
                                             const std::string& tmp_path) {
    Status saved = saveWeights(tmp_path, *network, metadata);
    if (!saved) return saved.error();
    auto predictor = Predictor::load(tmp_path, schema, PredictorOptions().setThreads(o.threads));
    fs::remove(tmp_path);
    if (!predictor) return predictor.error();
    PanopticEvaluator evaluator(schema);
    const int n = std::min<int>(o.max_validation_scans, static_cast<int>(scans.size()));
    for (int i = 0; i < n; ++i) {
      auto scan = SemanticKittiDataset::loadScan(scans[i]);
      if (!scan) return scan.error();
      auto gt = SemanticKittiDataset::loadLabels(scans[i], scan->size());
      if (!gt) return gt.error();
      auto pred = predictor->predict(*scan);
      if (!pred) return pred.error();
      Status added = evaluator.addScan(*gt, pred->labels);
      if (!added) return added.error();
    }
    const auto scores = evaluator.results();
    return std::make_pair(scores.pq, scores.miou);
  }
};

}  // namespace

std::string checkpointPathFor(const std::string& out) { return out + ".ckpt.h5"; }

Result<TrainingReport> train(const TrainingOptions& o, const LabelSchema& schema,
                             const TrainingCallback& on_progress) {
  if (o.out.empty()) return badInput("train: no output model path given");
  if (o.iterations <= 0) return badInput("train: iterations must be positive");
  if ((o.pseudo_iterations > 0 || o.pseudo_ratio > 0) && o.pseudo_dataset.empty()) {
    return badInput("train: --pseudo-iterations and --pseudo-ratio need --pseudo DIR");
  }
  if (o.pseudo_ratio < 0 || o.pseudo_ratio > 1) {
    return badInput("train: --pseudo-ratio must be in [0, 1]");
  }
  if (o.mix != "none" && o.mix != "lasermix" && o.mix != "things") {
    return badInput("train: --mix must be none, lasermix or things, not " + o.mix);
  }
  if (o.mix != "none" && o.pseudo_dataset.empty()) {
    return badInput(
        "train: --mix mixes simulated with pseudo-labelled scans: it needs --pseudo DIR");
  }
  if (o.mix_probability < 0 || o.mix_probability > 1 || o.remission_dropout < 0 ||
      o.remission_dropout > 1) {
    return badInput("train: --mix-probability and --remission-dropout must be in [0, 1]");
  }
  useIntraOpThreads(o.threads);  // one setting for the process, changed only when it differs
  auto preset = o.architecture_json.empty() ? EfficientLpsConfig::fromPreset(o.preset)
                                            : EfficientLpsConfig::fromJson(o.architecture_json);
  if (!preset) return preset.error();
  Run run(o, schema, *preset);
  run.config.setNumClasses(schema.numLearningClasses()).setThingClasses(schema.thingClasses());
  run.stuff = run.config.stuffClasses();

  const auto train_sequences =
      o.train_sequences.empty() ? splitSequences(schema, "train") : o.train_sequences;
  auto train_scans = labelledScans(o.dataset, train_sequences);
  if (!train_scans) return train_scans.error();
  std::vector<ScanEntry> val_scans;
  if (!o.val_sequences.empty()) {
    auto v = labelledScans(o.dataset, o.val_sequences);
    if (!v) return v.error();
    val_scans = *v;
  }
  std::vector<ScanEntry> pseudo_scans;
  if (!o.pseudo_dataset.empty()) {
    auto p = labelledScans(o.pseudo_dataset, {});
    if (!p) return p.error();
    pseudo_scans = *p;
  }
  if (!o.held_out.empty()) {
    std::vector<ScanEntry> every = *train_scans;
    every.insert(every.end(), pseudo_scans.begin(), pseudo_scans.end());
    Status clean = refuseHeldOutScans(every, o.held_out, "train");
    if (!clean) return clean.error();
  }

  // Network: Xavier (paper) or given weights; the architecture of --init wins.
  if (!o.init.empty()) {
    auto loaded = loadNetwork(o.init);
    if (!loaded) return loaded.error();
    run.network = loaded->network;
    run.config = loaded->config;
  } else {
    run.network = EfficientLps(run.config);
    initialiseXavier(*run.network, o.seed);
  }
  if (o.mix == "lasermix" && (o.mix_bands < 1 || o.mix_bands > run.config.input_height)) {
    return badInput("train: --mix-bands must be in [1, " + std::to_string(run.config.input_height) +
                    "] (the network's input rows)");
  }
  run.metadata = describeNetwork(run.config, schema, "");
  run.class_weights = classWeights(schema, run.config.num_classes);

  torch::optim::SGD optimizer(
      run.network->parameters(),
      torch::optim::SGDOptions(o.learning_rate).momentum(o.momentum).weight_decay(o.weight_decay));
  CheckpointState state;
  state.seed = o.seed;
  const std::string checkpoint = checkpointPathFor(o.out);
  if (!o.resume.empty()) {
    auto resumed = loadCheckpoint(o.resume, run.network, optimizer);
    if (!resumed) return resumed.error();
    state = *resumed;
  }
  LearningRateSchedule schedule;
  schedule.base = o.learning_rate;
  schedule.warmup_iterations = o.warmup_iterations;
  for (double f : o.lr_drops) schedule.milestones.push_back(static_cast<int64_t>(f * o.iterations));

  TrainingLog log(o.out + ".log.csv", o.out + ".loss.png");
  if (!o.resume.empty()) {
    Status loaded = log.loadExisting();
    if (!loaded) return loaded.error();
  }
  SampleRecipe recipe{run.config, run.metadata.mean, run.metadata.std, o.augment, {}};
  BatchCompositionOptions composition;
  composition.seed = o.seed;
  composition.pseudo_only_steps = std::min(o.pseudo_iterations, o.iterations);
  composition.pseudo_ratio = o.pseudo_ratio;
  composition.mixing.mode = o.mix == "lasermix" ? MixMode::kLaserMix
                            : o.mix == "things" ? MixMode::kThings
                                                : MixMode::kNone;
  composition.mixing.bands = o.mix_bands;
  composition.mixing.probability = o.mix_probability;
  composition.remission_dropout = o.remission_dropout;
  SampleLoader loader({*train_scans, pseudo_scans}, schema, recipe, o.batch_size, composition,
                      state.step, o.iterations);

  TrainingReport report;
  report.checkpoint_path = checkpoint;
  report.log_path = o.out + ".log.csv";
  report.plot_path = o.out + ".loss.png";
  const auto start = Clock::now();
  auto window_start = Clock::now();
  int64_t window_steps = 0;
  double rate = 0;
  run.network->train();
  const int64_t first_step = state.step;
  for (int64_t step = first_step; step < o.iterations; ++step) {
    torch::manual_seed(o.seed * 1315423911ull + static_cast<uint64_t>(step));
    const TrainingBatch batch = loader.next();
    if (!batch.error.empty()) return badInput(batch.error);
    const double lr = schedule.at(step);
    for (auto& group : optimizer.param_groups()) {
      static_cast<torch::optim::SGDOptions&>(group.options()).lr(lr);
    }
    const auto losses = run.losses(batch);
    torch::Tensor total = torch::zeros({});
    for (const auto& [name, value] : losses) total = total + value;
    if (!std::isfinite(total.item<double>())) {
      return internalError("train: the loss became " + std::to_string(total.item<double>()) +
                           " at step " + std::to_string(step) + "; lower --lr");
    }
    optimizer.zero_grad();
    total.backward();
    torch::nn::utils::clip_grad_norm_(run.network->parameters(), o.clip_norm);
    optimizer.step();
    const double total_value = total.item<double>();
    if (report.steps_run == 0) report.first_loss = total_value;
    report.final_loss = total_value;
    ++report.steps_run;
    ++window_steps;
    const double window = std::chrono::duration<double>(Clock::now() - window_start).count();
    if (window > 5.0) {
      rate = window_steps / window;
      window_steps = 0;
      window_start = Clock::now();
    } else if (rate == 0 && window > 0) {
      rate = window_steps / window;
    }
    state.step = step + 1;

    TrainingLogRow row;
    row.step = step;
    row.learning_rate = lr;
    row.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    row.losses["total"] = total_value;
    for (const auto& [name, value] : losses) row.losses[name] = value.item<double>();
    const bool last = step + 1 == o.iterations;
    if (!val_scans.empty() && ((step + 1) % o.validate_every == 0 || last)) {
      auto scores = run.validate(val_scans, o.out + ".validation.tmp.h5");
      if (!scores) return scores.error();
      row.validation_pq = scores->first;
      row.validation_miou = scores->second;
      run.network->train();
      if (scores->first > state.best_pq) {
        state.best_pq = scores->first;
        run.metadata.provenance = "lps train: preset " + o.preset + ", step " +
                                  std::to_string(step + 1) + ", validation PQ " +
                                  std::to_string(scores->first) + adaptationNote(o);
        Status saved = saveWeights(o.out, *run.network, run.metadata);
        if (!saved) return saved.error();
      }
    }
    if (step % o.log_every == 0 || last || row.validation_pq >= 0) {
      Status logged = log.append(row);
      if (!logged) return logged.error();
    }
    if ((step + 1) % o.checkpoint_every == 0 || last) {
      Status saved = saveCheckpoint(checkpoint, run.network, optimizer, run.metadata, state);
      if (!saved) return saved.error();
    }
    if (on_progress) {
      TrainingProgress p;
      p.step = step + 1;
      p.iterations = o.iterations;
      p.learning_rate = lr;
      p.total_loss = total_value;
      p.iterations_per_second = rate;
      p.eta_seconds = rate > 0 ? (o.iterations - step - 1) / rate : 0;
      for (const auto& [name, value] : row.losses) p.losses.emplace_back(name, value);
      p.validation_pq = row.validation_pq;
      p.validation_miou = row.validation_miou;
      on_progress(p);
    }
  }
  if (val_scans.empty()) {
    run.metadata.provenance = "lps train: preset " + o.preset + ", " +
                              std::to_string(o.iterations) + " iterations, no validation" +
                              adaptationNote(o);
    Status saved = saveWeights(o.out, *run.network, run.metadata);
    if (!saved) return saved.error();
  }
  report.best_pq = state.best_pq;
  report.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return report;
}

}  // namespace lps::inference
