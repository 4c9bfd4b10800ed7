#!/usr/bin/env bash
# The README's Slurm job array on a real Slurm: six rows of speech spoken by espeak-ng,
# split over three array tasks, must give the same bytes as one unsharded batch; then one
# row's files are deleted and its task resubmitted, and only that row may be made again.
#
#   slurm_test.sh PHONOSCOPE
#
# Exits 77 (skipped) when Slurm is not installed or not running. With
# PHONOSCOPE_SLURM_START=1 it starts a local one-node Slurm first (scripts/slurm-local.sh,
# needs root). PHONOSCOPE_SLURM_WORKDIR is where its scratch folder goes (default $TMPDIR
# or /tmp; on a cluster of several machines it must be a folder they all see);
# PHONOSCOPE_SLURM_TIMEOUT the seconds a job may take (default 900).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source_dir=$(cd "$here/../.." && pwd)
shards=3
timeout_s=${PHONOSCOPE_SLURM_TIMEOUT:-900}

say() { echo "slurm_test: $*"; }
fail() { say "FAILED: $*" >&2; exit 1; }
skip() { say "SKIPPED: $*"; exit 77; }
now() { date +%s.%N; }
since() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }'; }

[ $# -eq 1 ] || { echo "usage: $0 PHONOSCOPE" >&2; exit 2; }
program=$1
[ -x "$program" ] || fail "$program: not an executable"

# Slurm installed and running, or skip.
for tool in sbatch squeue sinfo scontrol scancel; do
  command -v "$tool" >/dev/null || skip "Slurm is not installed ($tool not found; Debian: apt-get install slurm-wlm munge)"
done
usable_nodes() { sinfo -h -t idle,mixed,allocated -o %n 2>/dev/null || true; }
if [ -z "$(usable_nodes)" ]; then
  if [ "${PHONOSCOPE_SLURM_START:-0}" = 1 ]; then
    say "starting a local Slurm (scripts/slurm-local.sh)"
    "$source_dir/scripts/slurm-local.sh" start || fail "scripts/slurm-local.sh could not start Slurm"
    [ -n "$(usable_nodes)" ] || fail "Slurm started but no node is usable: $(sinfo 2>&1 || true)"
  else
    skip "Slurm is not running or has no usable node (start one with scripts/slurm-local.sh, or set PHONOSCOPE_SLURM_START=1)"
  fi
fi
command -v espeak-ng >/dev/null || fail "espeak-ng not found (scripts/deps.sh installs it)"

# A scratch folder, kept when something fails; jobs of ours still queued are cancelled.
work=$(mktemp -d "${PHONOSCOPE_SLURM_WORKDIR:-${TMPDIR:-/tmp}}/phonoscope_slurm_XXXXXX")
jobs_submitted=()
passed=0
finish() {
  local j
  for j in "${jobs_submitted[@]}"; do scancel "$j" 2>/dev/null || true; done
  if [ "$passed" -eq 1 ]; then rm -rf "$work"; else say "scratch folder kept: $work" >&2; fi
}
trap finish EXIT
cd "$work"

# Six rows of speech, small clips.
sentences=("bin blue at f two now" "lay red by g nine soon" "place green in d five please"
           "bin red at s three now" "lay green by k seven soon" "set red with l zero again")
rows=${#sentences[@]}
mkdir speech
echo "audio,transcript,size" > manifest.csv
for i in "${!sentences[@]}"; do
  wav="speech/s$((i + 1)).wav"
  espeak-ng -s 190 -w "$wav" "${sentences[$i]}"
  printf '%s,%s,160x120\n' "$wav" "${sentences[$i]}" >> manifest.csv
done
ids=()
for ((r = 1; r <= rows; r++)); do ids+=("$(printf '%04d' "$r")"); done

# The reference: one unsharded batch.
t0=$(now)
"$program" --quiet batch manifest.csv --jobs 1 -o ref/ || fail "the unsharded batch failed"
ref_s=$(since "$t0")

# The job script: the README's lines, cut to $shards tasks of one CPU each (this may be a
# small machine). `phonoscope` is found on PATH, which sbatch passes on to the job.
readme_script() {
  awk '/^A Slurm job array/ { found = 1 } found && /^```sh$/ { inside = 1; next }
       inside && /^```$/ { exit } inside { print }' "$source_dir/README.md"
}
readme_script > readme-batch.sh
grep -q '^#SBATCH --array=0-15$' readme-batch.sh && grep -q -- '--shard $SLURM_ARRAY_TASK_ID/16 ' readme-batch.sh &&
  grep -q '^#SBATCH --cpus-per-task=4$' readme-batch.sh ||
  fail "the README's job array is not the one this test adapts (README.md, 'A Slurm job array'): $(cat readme-batch.sh)"
sed -e "s|^#SBATCH --array=0-15\$|#SBATCH --array=0-$((shards - 1))|" \
    -e "s|--shard \$SLURM_ARRAY_TASK_ID/16 |--shard \$SLURM_ARRAY_TASK_ID/$shards |" \
    -e 's|^#SBATCH --cpus-per-task=4$|#SBATCH --cpus-per-task=1|' readme-batch.sh > batch.sh
say "job script:"
sed 's/^/    /' batch.sh
mkdir bin
ln -s "$(readlink -f "$program")" bin/phonoscope
export PATH="$work/bin:$PATH"

# sbatch [ARGS...] batch.sh, then wait until the job has left the queue.
submit_and_wait() {
  local job start now
  job=$(sbatch --parsable "$@" batch.sh) || fail "sbatch refused the job"
  job=${job%%;*}
  jobs_submitted+=("$job")
  start=$(date +%s)
  while [ -n "$(squeue -h -j "$job" -o %i 2>/dev/null)" ]; do
    now=$(date +%s)
    [ $((now - start)) -lt "$timeout_s" ] || fail "job $job still queued or running after ${timeout_s}s: $(squeue -j "$job" 2>&1)"
    sleep 1
  done
  # Every task finished well, if the controller still remembers them (no accounting here).
  local states
  states=$(scontrol -o show job "$job" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | sort | uniq -c || true)
  if [ -n "$states" ] && echo "$states" | grep -vq 'JobState=COMPLETED'; then
    fail "job $job: tasks not all completed: $states; logs: $(cat slurm-"$job"_*.out 2>&1)"
  fi
  last_job=$job
}

# The array: every row's clip and metadata, the same bytes as the unsharded run.
t0=$(now)
submit_and_wait
array_s=$(since "$t0")
first_job=$last_job
for log in slurm-"$first_job"_*.out; do say "$log: $(tail -n 1 "$log")"; done
for id in "${ids[@]}"; do
  for f in "$id.mp4" "$id.json"; do
    [ -s "out/$f" ] || fail "out/$f missing after the array job"
    cmp -s "ref/$f" "out/$f" || fail "out/$f differs from the unsharded run's"
  done
done
expected=$(cd ref && ls | sort)
[ "$(cd out && ls | sort)" = "$expected" ] || fail "out/ holds other files than the unsharded run's: $(ls out)"

# Delete one row's outputs and resubmit the task that holds it: only that row is made.
gone_row=5
gone=$(printf '%04d' "$gone_row")
task=$(((gone_row - 1) % shards))
snapshot() { (cd out && for f in *; do [ "$f" = "$gone.mp4" ] || [ "$f" = "$gone.json" ] || stat -c '%n %i %y %s' "$f"; done); }
before=$(snapshot)
rm "out/$gone.mp4" "out/$gone.json"
sleep 1  # so a file made again could not share the old mtime by chance
t0=$(now)
submit_and_wait --array="$task"
resub_s=$(since "$t0")
resub_log="slurm-${last_job}_$task.out"
say "$resub_log: $(tail -n 1 "$resub_log")"
for f in "$gone.mp4" "$gone.json"; do
  [ -s "out/$f" ] || fail "out/$f not made again by task $task"
  cmp -s "ref/$f" "out/$f" || fail "out/$f made again differs from the unsharded run's"
done
after=$(snapshot)
[ "$before" = "$after" ] || fail "files of other rows changed on resubmission: $(diff <(echo "$before") <(echo "$after") || true)"
[ "$(cd out && ls | sort)" = "$expected" ] || fail "out/ holds other files after the resubmission: $(ls out)"
grep -q 'batch: 1 made, 1 already done, 0 failed' "$resub_log" ||
  fail "task $task's log does not say 1 made, 1 already done: $(cat "$resub_log")"

untouched=$(echo "$after" | wc -l)
printf 'slurm_test: %d rows, %d shards (job %s): same bytes as one unsharded batch; array %s s, unsharded %s s; resubmitted task %d (job %s) after deleting row %d: that row made again (%s s), the other %d files untouched\n' \
  "$rows" "$shards" "$first_job" "$array_s" "$ref_s" "$task" "$last_job" "$gone_row" "$resub_s" "$untouched"
passed=1
