#!/usr/bin/env bash
# The main job: certify the paper's example grasps (matrices and hand models) and audit Table I.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/scripts/setup.sh"
cd "$root"
sc=.venv/bin/symclosure

echo "== The paper's constraint matrices (eq. 41, eq. 47, Fig. 3a, eq. 55 scaled; Lynch & Park Ex. 12.7)"
for f in eq41 eq47 fig3a eq55_scaled lynch_park_12_7; do
    echo
    "$sc" certify "derivations/matrices/$f.json"
done

echo
echo "== Eq. 55 as printed (sqrt(3)/2) and the same contacts rotated by 17 degrees: the irrational paths"
for f in irrational_eq55 irrational_eq55_rotated17; do
    echo
    "$sc" certify "derivations/matrices/$f.json"
done

echo
echo "== The example hand models: M derived by sympy from each model, then certified (Table II: first order, and order 2 from the shapes where first order cannot decide)"
for f in fig3a fig3b fig3c fig3d fig4 sarah_like barrett_like; do
    echo
    "$sc" certify "derivations/$f.toml"
done

echo
echo "== Higher order (Table II's last row, Fig. 2): constraint functions certified at order 1, then exactly at order 2"
for f in fig3b fig3d fig2b fig2c disc; do
    echo
    "$sc" certify "derivations/second_order/$f.toml"
done

echo
echo "== Table I audited against the count rule n_u + n_c >= n_p + d + 1 (eq. 54)"
"$sc" audit catalogue/krut2010_table1.toml
