#!/usr/bin/env bash
# Study throughput over MPI ranks on this machine (docs/scaling.md): one small study run with
# `mpirun -n R` for each R given (default 1 2 3, one thread per rank, oversubscribed past the
# core count), its trials per second from meta.json, the ratio to one rank, the CPU seconds of
# every rank together (trials per CPU second fall when the ranks' own overhead grows), and
# rank 0's cost per run of bookkeeping (the replay of a finished study with --resume: no
# trial is walked).
#
#   bench/mpi_scaling.sh [--wearlab build/src/cli/wearlab] [RANKS...]
#
# Then the same study without MPI with --jobs 1 and --jobs 2 (rows `jobs1`, `jobs2`, ratio to
# one rank): the thread pool's scaling, the ceiling of what two ranks can reach on this machine.
#
# The target is a ratio of at least 1.9 at two ranks on two free cores. The numbers are only
# comparable within one invocation: it runs every rank count back to back on the same load.
set -euo pipefail

source_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
wearlab="${source_dir}/build/src/cli/wearlab"
if [ "${1:-}" = "--wearlab" ]; then
  wearlab="$2"
  shift 2
fi
ranks=("$@")
if [ ${#ranks[@]} -eq 0 ]; then ranks=(1 2 3); fi
command -v mpirun > /dev/null || { echo "mpi_scaling: no mpirun (install openmpi-bin)" >&2; exit 77; }
[ -x "${wearlab}" ] || { echo "mpi_scaling: no ${wearlab} (build the wearlab target)" >&2; exit 2; }

work="$(mktemp -d "${TMPDIR:-/tmp}/wearlab-mpi-scaling.XXXXXX")"
trap 'rm -rf "${work}"' EXIT

# the quick study's learners, 3 x 8 seeds x 3 trials (24 short runs, so that the last run to end
# leaves little idle time), on a one-lap course of 0.3 m so
# that it takes seconds: a trial is about a quarter of the thesis course's, which makes rank 0's
# share of the work four times larger than in a real study (a conservative ratio)
cat > "${work}/spec.toml" <<'EOF'
[study]
name = "mpi-scaling"
seed = 1
seeds = 8
budget = 3
population = 3
rest_s = 5.0
[protocol]
laps = 1
box_gap_m = 0.9
[[learner]]
name = "deal"
[[learner]]
name = "ga"
[[learner]]
name = "hill-climbing"
EOF

as_root=()
if [ "$(id -u)" -eq 0 ]; then as_root=(--allow-run-as-root); fi

printf '%-6s %8s %8s %10s %8s %8s %12s\n' ranks trials wall_s trials_s ratio cpu_s trials_cpu_s
base=""
for r in "${ranks[@]}" jobs1 jobs2; do
  out="${work}/ranks-${r}"
  case "${r}" in
    jobs*) launch=() threads="${r#jobs}" ;;
    *) launch=(mpirun "${as_root[@]}" --oversubscribe --mca btl_tcp_if_include lo --mca oob_tcp_if_include lo -n "${r}")
       threads=1 ;;
  esac
  /usr/bin/time -f '%U %S' -o "${work}/cpu-${r}" "${launch[@]}" \
    "${wearlab}" study "${work}/spec.toml" --out "${out}" --jobs "${threads}" --no-plot > /dev/null 2> "${work}/log-${r}"
  read -r trials wall < <(/usr/bin/python3 -c 'import json,sys; m=json.load(open(sys.argv[1])); print(m["trials_this_session"], m["wall_s"])' "${out}/meta.json")
  rate=$(/usr/bin/python3 -c "print(f'{${trials}/${wall}:.3f}')")
  if [ -z "${base}" ]; then base="${rate}"; fi
  ratio=$(/usr/bin/python3 -c "print(f'{${rate}/${base}:.2f}')")
  read -r user system < "${work}/cpu-${r}"
  cpu=$(/usr/bin/python3 -c "print(f'{${user}+${system}:.1f}')")
  per_cpu=$(/usr/bin/python3 -c "print(f'{${trials}/(${user}+${system}):.3f}')")
  printf '%-6s %8s %8.1f %10s %8s %8s %12s\n' "${r}" "${trials}" "${wall}" "${rate}" "${ratio}" "${cpu}" "${per_cpu}"
done

# rank 0's bookkeeping per run: replaying every finished journal (what rank 0 does once per run
# a worker finishes) and writing the tables, with no trial
first="${work}/ranks-${ranks[0]}"
start=$(date +%s.%N)
"${wearlab}" study "${work}/spec.toml" --out "${first}" --jobs 1 --resume --no-plot > /dev/null 2>&1
end=$(date +%s.%N)
/usr/bin/python3 -c "print(f'rank 0 replay + tables: {(${end}-${start}):.2f} s for 24 runs, {(${end}-${start})/24*1000:.0f} ms per run')"
