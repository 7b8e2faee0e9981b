// `lps train`: trains EfficientLPS on a SemanticKITTI-layout dataset (real or simulated).

#include <cstdio>
#include <iomanip>
#include <iostream>

#include "app/lps/CliSupport.h"
#include "app/lps/Subcommands.h"
#include "inference/Trainer.h"
#include "model/io/AtomicFile.h"
#include "model/io/SemanticKittiDataset.h"

namespace lps::cli {
namespace {

struct TrainCliOptions {
  inference::TrainingOptions training;
  std::string train_sequences, val_sequences, schema_path, architecture_path;
  bool no_semantic = false, no_instance = false, no_refine = false, no_augment = false;
};

void printProgress(const inference::TrainingProgress& p) {
  std::cerr << "step " << p.step << "/" << p.iterations << "  lr " << std::setprecision(3)
            << p.learning_rate << "  loss " << std::setprecision(4) << p.total_loss;
  for (const auto& [name, value] : p.losses) {
    if (name != "total") std::cerr << "  " << name << " " << std::setprecision(3) << value;
  }
  std::cerr << "  " << std::setprecision(3) << p.iterations_per_second << " it/s  ETA "
            << static_cast<int>(p.eta_seconds / 60) << " min";
  if (p.validation_pq >= 0) {
    std::cerr << "  val PQ " << std::setprecision(4) << p.validation_pq * 100 << "% mIoU "
              << p.validation_miou * 100 << "%";
  }
  std::cerr << "\n";
}

int runTrain(TrainCliOptions o) {
  auto schema = loadSchema(o.schema_path);
  if (!schema) return fail(schema.error());
  if (!o.architecture_path.empty()) {
    auto json = readWholeFile(o.architecture_path);
    if (!json) return fail(json.error());
    o.training.architecture_json = *json;
  }
  o.training.train_sequences = parseSequenceList(o.train_sequences);
  o.training.val_sequences = parseSequenceList(o.val_sequences);
  o.training.semantic_loss = !o.no_semantic;
  o.training.instance_loss = !o.no_instance;
  o.training.refine_loss = !o.no_refine;
  o.training.augment = !o.no_augment;
  const int64_t every = o.training.log_every;
  auto report =
      inference::train(o.training, *schema, [every](const inference::TrainingProgress& p) {
        if (p.step % every == 0 || p.step == p.iterations || p.validation_pq >= 0) printProgress(p);
      });
  if (!report) return fail(report.error());
  std::cout << "trained " << report->steps_run << " steps in " << report->seconds << " s; loss "
            << report->first_loss << " -> " << report->final_loss;
  if (report->best_pq >= 0) std::cout << "; best validation PQ " << report->best_pq * 100 << "%";
  std::cout << "\nmodel " << o.training.out << "\ncheckpoint " << report->checkpoint_path
            << "\nlog " << report->log_path << "\nplot " << report->plot_path << "\n";
  return kSuccess;
}

}  // namespace

void addTrainCommand(CLI::App& app, Runner& run) {
  const auto [cmd, o] = addSubcommand<TrainCliOptions>(
      app, run, "train", "Train EfficientLPS (SGD, paper schedule)", runTrain);
  auto& t = o->training;
  cmd->add_option("--preset", t.preset, "Architecture preset")
      ->check(CLI::IsMember({"lite", "b5"}));
  cmd->add_option("--architecture", o->architecture_path,
                  "Architecture JSON (as model-info prints it); overrides --preset");
  cmd->add_option("--dataset", t.dataset, "SemanticKITTI-layout dataset")->required();
  cmd->add_option("--train-sequences", o->train_sequences, "e.g. 00,01 (default: schema split)");
  cmd->add_option("--val-sequences", o->val_sequences, "e.g. 08 (validation PQ picks the best)");
  cmd->add_option("--iterations", t.iterations, "Training steps")->check(CLI::PositiveNumber);
  cmd->add_option("--out", t.out, "Output model .h5 (best by validation PQ)")->required();
  cmd->add_option("--init", t.init, "Start from these weights");
  cmd->add_option("--resume", t.resume, "Resume from a checkpoint (<out>.ckpt.h5)");
  cmd->add_option("--pseudo", t.pseudo_dataset,
                  "Real scans with pseudo labels (`lps pseudo generate --out`); their unlabelled "
                  "points are ignored by the losses");
  cmd->add_option("--pseudo-iterations", t.pseudo_iterations,
                  "First steps on the pseudo labels only (the paper's schedule)");
  cmd->add_option("--pseudo-ratio", t.pseudo_ratio,
                  "After those, this share of each batch's scans from --pseudo (0 = none)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--mix", t.mix,
                  "Cross-domain mixing of simulated and pseudo-labelled scans: none | lasermix "
                  "(swap inclination bands of the range image) | things (paste simulated things "
                  "into the real scans)")
      ->check(CLI::IsMember({"none", "lasermix", "things"}));
  cmd->add_option("--mix-bands", t.mix_bands, "LaserMix: inclination bands (rows in equal groups)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--mix-probability", t.mix_probability,
                  "Share of the scans mixed with one of the other domain (things: of the real)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--remission-dropout", t.remission_dropout,
                  "Probability that a scan's remission is set to 0 (robustness to x y z scans)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--held-out", t.held_out,
                  "Validation dataset: refuse to train on any scan with the same points");
  cmd->add_option("--threads", t.threads, "CPU threads")->check(CLI::Range(1, 256));
  cmd->add_option("--seed", t.seed, "Seed of initialisation, sampling and augmentation");
  cmd->add_option("--batch", t.batch_size, "Scans per step")->check(CLI::Range(1, 64));
  cmd->add_option("--lr", t.learning_rate, "Base learning rate (paper 0.07)");
  cmd->add_option("--warmup", t.warmup_iterations, "Warm-up steps");
  cmd->add_option("--clip", t.clip_norm, "Gradient norm clip");
  cmd->add_option("--ohem", t.ohem_fraction, "Keep this fraction of hardest pixels (1 = all)");
  cmd->add_option("--validate-every", t.validate_every, "Steps between validations");
  cmd->add_option("--checkpoint-every", t.checkpoint_every, "Steps between checkpoints");
  cmd->add_option("--log-every", t.log_every, "Steps between log lines");
  cmd->add_option("--max-val-scans", t.max_validation_scans, "Validation scans used");
  addSchemaOption(cmd, o->schema_path);
  cmd->add_flag("--no-semantic-loss", o->no_semantic, "Ablation: drop L_semantic");
  cmd->add_flag("--no-instance-loss", o->no_instance, "Ablation: drop L_instance");
  cmd->add_flag("--no-refine-loss", o->no_refine, "Ablation: drop the periphery loss");
  cmd->add_flag("--no-augment", o->no_augment, "Train without 3D augmentation");
}

}  // namespace lps::cli

LPS_SUBCOMMAND(lps::cli::addTrainCommand);
