#!/usr/bin/env bash
# Rewrites the scene tests' goldens (Goldens/vulkan/, Goldens/gl/) and the README's pictures
# (Pictures/, from the Vulkan goldens) from the current build. Run it only after looking at the failing cases' actual images and heat maps
# (build/release/Tests/SceneTests/output/) and deciding the new images are right; then commit.
set -euo pipefail
cd "$(dirname "$0")/../.."
cmake --build --preset release --target hbao_scene_tests
./build/release/Tests/SceneTests/hbao_scene_tests --update-goldens
./build/release/Tests/SceneTests/hbao_scene_tests --rhi gl --update-goldens
git status --short Tests/SceneTests
