#!/usr/bin/env bash
# Regenerates the README's picture from the default (scanned) head: the four lid methods
# at 15° up and 15° down (the thesis's Figs. 4.6-4.7, done with palpebra's renderer).
set -euo pipefail
cd "$(dirname "$0")/.."
build/release/bin/palpebra render --compare eyeball-only,waters-linear,eye-muscle,palpebra \
  --pitches 15,-15 --camera left-eye --size 420x300 --out docs/images/readme.png
