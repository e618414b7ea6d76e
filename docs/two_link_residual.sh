#!/usr/bin/env bash
# docs/two_link_residual_time.csv and docs/two_link_residual_elbow.csv: the modal residual at T that flexarm simulate
# reports for the laboratory arm's +90/+90 deg move planned on the nonlinear model and on the arm linearised at the
# mid elbow angle, against T (elbow from 0 deg) and against the elbow's start angle (T = 2 s); docs/two_link.md.
# Run from the repository root after the release build: bash docs/two_link_residual.sh && gnuplot docs/two_link_residual.gp
set -euo pipefail
flexarm=${FLEXARM:-build/release/src/cli/flexarm}
residual() {  # residual FROM_ELBOW T [--linearized]: the report's "at T modal residual"
  "$flexarm" simulate --params data/two_link_arm.yaml --from "0,$1" --to "90,$(($1 + 90))" --time "$2" --settle 0 \
    --rate 200 ${3:+"$3"} -o /dev/null 2>&1 >/dev/null | sed -n 's/.*at T modal residual \([^ ]*\) .*/\1/p'
}
{
  echo "T,nonlinear,linearized"
  for t in 0.5 0.75 1 1.5 2 2.5 3 4 5; do echo "$t,$(residual 0 "$t"),$(residual 0 "$t" --linearized)"; done
} > docs/two_link_residual_time.csv
{
  echo "elbow_from_deg,nonlinear,linearized"
  for e in -135 -90 -45 0 45 90 135; do echo "$e,$(residual "$e" 2),$(residual "$e" 2 --linearized)"; done
} > docs/two_link_residual_elbow.csv
