#!/usr/bin/env bash
# Builds Mensura (Release) and starts the designer on its built-in default population.
# Installs missing Debian packages first. Extra arguments go to `mensura`.
set -euo pipefail
cd "$(dirname "$0")/.."

tools/install-deps.sh build
cmake --preset release
cmake --build --preset release -j "$(nproc)" --target mensura mensura-cli
exec build/release/app/mensura/mensura "$@"
