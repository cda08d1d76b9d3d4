#!/usr/bin/env bash
# The main job: install dependencies, build ltlc (release), and run the
# paper's example (Loizou & Kyriakopoulos 2004, Sec. IV) as far as the
# pipeline goes. Artifacts go to out/loizou2004/.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target ltlc
exec ./scripts/main-job.sh build/release/cli/ltlc
