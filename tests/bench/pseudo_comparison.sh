#!/usr/bin/env bash
# The pseudo-labelling comparison of issue #6 (the paper's table, on simulated data), end to end
# through the CLI: a teacher trained on labelled sequence 00 only; regularised pseudo labels
# (grid search with a PQ cutoff, P_limit 50) and naive ones (default parameters, no P_limit) of
# two unlabelled sequences; students trained on each pseudo set first, then on sequence 00, with
# the teacher's total steps; all three evaluated on a held-out sequence simulated with another
# seed. Usage: tests/bench/pseudo_comparison.sh BUILD_DIR WORK_DIR [ARCH.json]
# (default architecture: `lps model-info --json`'s "architecture" of a model, or preset lite).
set -euo pipefail
L="$1/app/lps"; W="$2"; ARCH="${3:-}"
IT=${IT:-600}; PIT=${PIT:-300}; CUTOFF=${CUTOFF:-0.07}
mkdir -p "$W" && cd "$W"
[ -d sim ] || "$L" simulate --out sim --sequences 00,04 --scans 400 --seed 7 --threads 2 >/dev/null
[ -d unlabelled ] || { "$L" simulate --out unlabelled --sequences 10,11 --scans 80 --seed 55 >/dev/null
  rm -rf unlabelled/sequences/*/labels; }
[ -d heldout ] || "$L" simulate --out heldout --sequences 08 --scans 50 --seed 99 >/dev/null
cat > grid.yaml <<'GRID'
rpn_proposals: [1000]
rcnn_score_threshold: [0.05, 0.3]
confidence_threshold: [0.5, 0.7]
overlap_threshold: [0.5]
min_stuff_area: [64]
softmax_threshold: [0.0, 0.5, 0.7, 0.9]
GRID
net=(--preset lite); [ -n "$ARCH" ] && net=(--architecture "$ARCH")
common=(--dataset sim --train-sequences 00 --val-sequences 04 --max-val-scans 10
  --validate-every 200 --iterations "$IT" --threads 1 --batch 2 --lr 0.02 --warmup 50
  --checkpoint-every 100000 --log-every 50 --seed 1)
[ -f teacher.h5 ] || "$L" train "${net[@]}" "${common[@]}" --out teacher.h5 2> teacher.log
"$L" pseudo search --model teacher.h5 --dataset sim --sequences 04 --max-scans 10 \
  --grid grid.yaml --pq-cutoff "$CUTOFF" --out search.csv --best best.yaml --json > search.json
[ -d regularised ] || "$L" pseudo generate --model teacher.h5 --params best.yaml \
  --dataset unlabelled --out regularised --p-limit 50 --json > regularised.json
[ -d naive ] || "$L" pseudo generate --model teacher.h5 --dataset unlabelled --out naive \
  --p-limit 0 --json > naive.json
for set in regularised naive; do
  [ -f "student-$set.h5" ] || "$L" train "${net[@]}" "${common[@]}" --pseudo "$set" \
    --pseudo-iterations "$PIT" --out "student-$set.h5" 2> "student-$set.log"
done
for m in teacher student-naive student-regularised; do
  [ -d "pred-$m" ] || "$L" predict --model "$m.h5" --dataset heldout --out "pred-$m" >/dev/null
  echo "== $m"; "$L" eval --dataset heldout --predictions "pred-$m" | tail -6
done
