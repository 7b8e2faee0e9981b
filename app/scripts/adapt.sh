#!/usr/bin/env bash
# Sim-to-real adaptation by self-training (issue 25): a teacher trained on simulated labels
# pseudo-labels real unlabelled scans (`lps pseudo generate`, the paper's regularised labels);
# a student trains on the simulated labels plus the real pseudo labels (their unlabelled points
# ignored by the losses), optionally with LaserMix and remission dropout; the student is the
# next round's teacher. Every stage leaves its result in the work folder and is skipped when
# rerun, and training resumes from its checkpoint, so an interrupted run continues where it
# stopped.
#
# The validation scans are never trained on: a --real path inside the held-out dataset is
# refused, and `lps check-held-out` refuses the whole run when any real scan has the points of a
# held-out scan (the run's frames 0-2 are the labelled frames of ../shared/data/semantickitti,
# stored as PCD).
#
# Usage: app/scripts/adapt.sh --sim DATASET --real PATH [--real PATH ...] --work DIR [options]
#   --sim DATASET          simulated SemanticKITTI-layout dataset with labels
#   --real PATH            a real scan (.bin, .pcd) or a folder searched for them; repeatable
#   --work DIR             work folder (made; rerun with the same arguments to resume)
#   --lps BIN              the lps binary (default: build/app/lps of this checkout)
#   --held-out DATASET     validation set never trained on (default ../shared/data/semantickitti)
#   --held-out-xyz DATASET the same scans without remission, evaluated too (default: frames 0-2
#                          of ../shared/data/semantickitti_seq00_run, x y z PCDs, when present)
#   --rounds N             self-training rounds (default 2)
#   --teacher MODEL        round 0 teacher (default: trained here on --sim alone)
#   --preset NAME | --architecture JSON   network (default preset lite)
#   --train-sequences S, --val-sequences S   of --sim (default: schema split, no validation)
#   --teacher-iterations N, --student-iterations N   (default 2000, 2000)
#   --pseudo-ratio R       share of each batch from the real pseudo labels (default 0.5)
#   --mix none|lasermix|things, --mix-bands N, --mix-probability P   (default lasermix, 4, 0.5)
#   --remission-dropout P  (default 0.3)
#   --params YAML          control parameters for `lps pseudo generate` (default: its defaults)
#   --p-limit N            drop pseudo instances under N points (default 50)
#   --ground-consistent    drop pseudo labels the scan's ground segmentation contradicts
#   --student-from-scratch students start from Xavier weights, not from their teacher
#   --threads N, --seed S, --batch B, --lr LR, --warmup N, --checkpoint-every N
#   --                     everything after goes to every `lps train` as is
# Result: WORK/round-N/student.h5 of the last round, also linked as WORK/final.h5; each round's
# held-out figures (`lps eval`) in WORK/round-N/heldout-eval.txt and, without remission,
# heldout-xyz-eval.txt, when those sets have labels (evaluating is not training on them).
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
lps="$repo/build/app/lps"
held_out="$repo/../shared/data/semantickitti"
held_out_xyz=""
run_frames="$repo/../shared/data/semantickitti_seq00_run/sequences/00"
sim="" work="" teacher="" net=(--preset lite) rounds=2
teacher_iterations=2000 student_iterations=2000 pseudo_ratio=0.5
mix=lasermix mix_bands=4 mix_probability=0.5 remission_dropout=0.3
params="" p_limit=50 ground_consistent=0 from_scratch=0 threads=1 seed=1 batch=2 lr=0.02 warmup=150
checkpoint_every=50 train_sequences="" val_sequences=""
real=() extra=()

die() { echo "adapt.sh: $*" >&2; exit 2; }
while [ $# -gt 0 ]; do
  case "$1" in
    --sim) sim="$2"; shift 2 ;;
    --real) real+=("$2"); shift 2 ;;
    --work) work="$2"; shift 2 ;;
    --lps) lps="$2"; shift 2 ;;
    --held-out) held_out="$2"; shift 2 ;;
    --held-out-xyz) held_out_xyz="$2"; shift 2 ;;
    --rounds) rounds="$2"; shift 2 ;;
    --teacher) teacher="$2"; shift 2 ;;
    --preset) net=(--preset "$2"); shift 2 ;;
    --architecture) net=(--architecture "$2"); shift 2 ;;
    --train-sequences) train_sequences="$2"; shift 2 ;;
    --val-sequences) val_sequences="$2"; shift 2 ;;
    --teacher-iterations) teacher_iterations="$2"; shift 2 ;;
    --student-iterations) student_iterations="$2"; shift 2 ;;
    --pseudo-ratio) pseudo_ratio="$2"; shift 2 ;;
    --mix) mix="$2"; shift 2 ;;
    --mix-bands) mix_bands="$2"; shift 2 ;;
    --mix-probability) mix_probability="$2"; shift 2 ;;
    --remission-dropout) remission_dropout="$2"; shift 2 ;;
    --params) params="$2"; shift 2 ;;
    --p-limit) p_limit="$2"; shift 2 ;;
    --ground-consistent) ground_consistent=1; shift ;;
    --student-from-scratch) from_scratch=1; shift ;;
    --threads) threads="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    --batch) batch="$2"; shift 2 ;;
    --lr) lr="$2"; shift 2 ;;
    --warmup) warmup="$2"; shift 2 ;;
    --checkpoint-every) checkpoint_every="$2"; shift 2 ;;
    --) shift; extra=("$@"); break ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) die "unknown option $1 (see --help)" ;;
  esac
done
[ -n "$sim" ] && [ -n "$work" ] && [ ${#real[@]} -gt 0 ] || die "--sim, --real and --work are required"
[ -x "$lps" ] || die "$lps: no lps binary (build first or pass --lps)"
[ -d "$sim/sequences" ] || die "$sim: not a SemanticKITTI-layout dataset (no sequences/)"
[ -d "$held_out/sequences" ] || die "$held_out: held-out dataset not found (pass --held-out)"
[ "$rounds" -ge 1 ] 2>/dev/null || die "--rounds must be at least 1"
mkdir -p "$work"
work="$(cd "$work" && pwd)"
held_out="$(realpath "$held_out")"
log() { echo "adapt.sh: $*" >&2; }

# --- The real scans: links in WORK/real/sequences/00/velodyne, their sources in sources.txt.
list="$work/real-sources.new"
: > "$list"
for path in "${real[@]}"; do
  [ -e "$path" ] || die "$path: no such file or folder"
  if [ -d "$path" ]; then
    find -L "$path" -type f \( -name '*.bin' -o -name '*.pcd' \) | LC_ALL=C sort
  else
    echo "$path"
  fi | while IFS= read -r scan; do
    absolute="$(realpath "$scan")"  # links resolved: a link into the held-out set is caught
    case "$absolute" in
      "$held_out"/*) die "$scan lies in the held-out dataset $held_out: refusing to train on it" ;;
    esac
    echo "$absolute"
  done >> "$list"
done
[ -s "$list" ] || die "no .bin or .pcd scans under the --real paths"
real_set="$work/real"
if [ -f "$real_set/sources.txt" ]; then
  cmp -s "$list" "$real_set/sources.txt" ||
    die "$work was made from other real scans (see $real_set/sources.txt): use a new --work"
  rm "$list"
else
  rm -rf "$real_set"
  velodyne="$real_set/sequences/00/velodyne"
  mkdir -p "$velodyne"
  frame=0
  while IFS= read -r scan; do
    ext="${scan##*.}"
    ln -s "$scan" "$velodyne/$(printf %06d "$frame").$ext"
    frame=$((frame + 1))
  done < "$list"
  mv "$list" "$real_set/sources.txt"
  log "$frame real scans linked into $real_set"
fi
# Refuses when a real scan has the points of a held-out scan, whatever its file name or format.
"$lps" check-held-out --dataset "$real_set" --held-out "$held_out" >&2 ||
  die "the real scans hold validation scans (above): remove them from the --real input"

# --- Training, resumable: an existing checkpoint is continued, a finished model is kept.
train() {  # train OUT [lps train options...]
  local out="$1"; shift
  if [ -f "$out.done" ]; then log "kept $out"; return; fi
  local resume=()
  [ -f "$out.ckpt.h5" ] && resume=(--resume "$out.ckpt.h5") && log "resuming $out"
  local sequences=()
  [ -n "$train_sequences" ] && sequences+=(--train-sequences "$train_sequences")
  [ -n "$val_sequences" ] && sequences+=(--val-sequences "$val_sequences")
  if ! "$lps" train "${net[@]}" --dataset "$sim" "${sequences[@]}" --out "$out" \
    --threads "$threads" --seed "$seed" --batch "$batch" --lr "$lr" --warmup "$warmup" \
    --checkpoint-every "$checkpoint_every" --held-out "$held_out" "${resume[@]}" "$@" \
    "${extra[@]}" > "$out.stdout" 2> "$out.stderr"; then
    tail -n 3 "$out.stderr" >&2
    die "training $out failed (its log: $out.stderr)"
  fi
  touch "$out.done"
}

# The validation scans without remission: the run's frames 0-2 are PCDs of x y z only.
if [ -z "$held_out_xyz" ] && [ -f "$run_frames/labels/000002.label" ]; then
  held_out_xyz="$work/heldout-xyz"
  mkdir -p "$held_out_xyz/sequences/00/velodyne" "$held_out_xyz/sequences/00/labels"
  for f in 000000 000001 000002; do
    ln -sfn "$(realpath "$run_frames/velodyne/$f.pcd")" "$held_out_xyz/sequences/00/velodyne/$f.pcd"
    ln -sfn "$(realpath "$run_frames/labels/$f.label")" "$held_out_xyz/sequences/00/labels/$f.label"
  done
fi

# The held-out figures of a model (evaluation, not training), for each set that has labels.
evaluate() {  # evaluate MODEL DIR
  local set name
  for pair in "$held_out:heldout" "$held_out_xyz:heldout-xyz"; do
    set="${pair%:*}" name="${pair##*:}"
    [ -n "$set" ] && [ ! -f "$2/$name-eval.txt" ] || continue
    find "$set/sequences" -path '*/labels/*.label' -print -quit | grep -q . || continue
    "$lps" predict --model "$1" --dataset "$set" --out "$2/$name-pred" --threads "$threads" \
      > /dev/null
    "$lps" eval --dataset "$set" --predictions "$2/$name-pred" > "$2/$name-eval.tmp"
    mv "$2/$name-eval.tmp" "$2/$name-eval.txt"
  done
}

mkdir -p "$work/round-0"
if [ -n "$teacher" ]; then
  [ -f "$teacher" ] || die "$teacher: no such teacher model"
  ln -sfn "$(realpath "$teacher")" "$work/round-0/student.h5"
else
  log "round 0: teacher on simulated labels only"
  train "$work/round-0/student.h5" --iterations "$teacher_iterations"
fi
evaluate "$work/round-0/student.h5" "$work/round-0"

for round in $(seq 1 "$rounds"); do
  previous="$work/round-$((round - 1))/student.h5"
  dir="$work/round-$round"
  mkdir -p "$dir"
  log "round $round: pseudo labels of the real scans by $previous"
  generate=(--model "$previous" --dataset "$real_set" --out "$dir/pseudo" --p-limit "$p_limit"
            --threads "$threads")
  [ -n "$params" ] && generate+=(--params "$params")
  [ "$ground_consistent" = 1 ] && generate+=(--ground-consistent)
  [ -f "$dir/pseudo/manifest.json" ] || "$lps" pseudo generate "${generate[@]}" > "$dir/pseudo.txt"
  init=()
  [ "$from_scratch" = 1 ] || init=(--init "$previous")
  log "round $round: student on simulated + pseudo labels"
  train "$dir/student.h5" --iterations "$student_iterations" "${init[@]}" --pseudo "$dir/pseudo" \
    --pseudo-ratio "$pseudo_ratio" --mix "$mix" --mix-bands "$mix_bands" \
    --mix-probability "$mix_probability" --remission-dropout "$remission_dropout"
  evaluate "$dir/student.h5" "$dir"
done
ln -sfn "round-$rounds/student.h5" "$work/final.h5"
log "done: $work/final.h5"
for round in $(seq 0 "$rounds"); do
  for name in heldout heldout-xyz; do
    f="$work/round-$round/$name-eval.txt"
    [ -f "$f" ] && { echo "== round $round, $name"; cat "$f"; }
  done
done
exit 0
