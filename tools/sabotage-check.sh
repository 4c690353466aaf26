#!/usr/bin/env bash
# Breaks the renderer on purpose, one known bug at a time, and lists which NON-golden tests catch
# each break: the evidence that the suite's oracles can fail for the right reason
# (docs/golden-tests.md, "Sabotage table"). Not part of ctest (it rebuilds once per sabotage).
#
#   tools/sabotage-check.sh [--keep] [--with-cli] [--tests REGEX] [NAME...]        (no NAME: all)
#
# Works in a scratch git worktree of HEAD beside the repository (../pbrender-sabotage, removed at
# the end unless --keep), builds there, and for each sabotage: resets the tree, applies one edit,
# checks the edit took, rebuilds, runs every ctest test except the golden ones and the slower CLI
# ones (-LE 'golden|cli'; --with-cli includes the CLI tests; --tests REGEX runs only the ctest
# tests matching REGEX instead) and prints the failing tests. Ends with a markdown table; a
# sabotage no test catches exits 1.
set -uo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
scratch="$(cd "$repo/.." && pwd)/pbrender-sabotage"
keep=0
exclude='golden|cli'
only=""
wanted=()
while [[ $# -gt 0 ]]; do
    case "$1" in
        --keep) keep=1 ;;
        --with-cli) exclude='golden' ;;
        --tests) only="$2"; shift ;;
        -h|--help) sed -n '2,12p' "${BASH_SOURCE[0]}"; exit 0 ;;
        *) wanted+=("$1") ;;
    esac
    shift
done

# name | file | perl substitution (applied with perl -0pi -e) | what it breaks. Each edit keeps the
# variables it disables in use, so the -Werror build still compiles.
sabotages=(
    "fresnel-dropped|shaders/shared/brdf.h|s/return f0 \+ \(vec3\(1\.0f\) - f0\) \* fresnelWeight\(VoH\);/return f0 + 0.0f * VoH;/|F = F0: no Fresnel rise toward grazing"
    "k-values-swapped|shaders/shared/brdf.h|s/PBR_FN float kIbl\(float alpha\) \{ return alpha \* 0\.5f; \}/PBR_FN float kIbl(float alpha) { return (sqrt(alpha) + 1.0f) * (sqrt(alpha) + 1.0f) \/ 8.0f; }/; s/PBR_FN float kPunctual\(float roughness\) \{ return \(roughness \+ 1\.0f\) \* \(roughness \+ 1\.0f\) \/ 8\.0f; \}/PBR_FN float kPunctual(float roughness) { return roughness * roughness * 0.5f; }/|Smith k: IBL gets (r+1)²/8, lights get α/2"
    "sh-unrotated|shaders/pbr.frag|s/shIrradiance\(frame\.sh, environmentDirection\(n, frame\.env\)\)/shIrradiance(frame.sh, n)/|diffuse SH looked up with the unrotated normal"
    "backface-tangent-unflipped|shaders/pbr.frag|s/        s\.tangent = -s\.tangent;\n//|back faces flip N and B but not T"
    "prefilter-level-off-by-one|src/render/ibl_precompute.cpp|s/\.roughness = out\.mipLevels > 1 \? float\(m\) \/ float\(out\.mipLevels - 1\) : 0\.0f/.roughness = out.mipLevels > 1 ? std::min(1.0f, float(m + 1) \/ float(out.mipLevels - 1)) : 0.0f/|prefiltered level m holds roughness (m+1)/(L−1)"
    "ambient-doubled|shaders/pbr.frag|s/vec3 ambient = frame\.shading\.x \* s\.baseColor \* s\.occlusion;/vec3 ambient = 2.0 * frame.shading.x * s.baseColor * s.occlusion;/|ambient term counted twice"
    "light-17-dropped|src/scene/frame_lights.cpp|s/    if \(lights\.size\(\) > size_t\(shader::kMaxLights\)\)/    if (lights.size() > 16) lights.resize(16);\n    if (lights.size() > size_t(shader::kMaxLights))/|only the first 16 lights reach the shader"
    "ms-ess-without-b|shaders/shared/shading_terms.glsl|s/return energyCompensation\(f0, ab\.x \+ ab\.y\);/return energyCompensation(f0, ab.x);/|multiple scattering divides by A instead of Ess = A + B"
    "supersample-tile-shifted|src/render/supersample.cpp|s/const float cx = \(2\.0f \* x0 \+ w\) \/ float\(width\) - 1\.0f/const float cx = (2.0f * x0 + w + 1) \/ float(width) - 1.0f/|supersampled tiles cropped half a pixel off"
    "panorama-point-sampled|src/environment/panorama.cpp|s/return std::clamp\(int\(std::ceil\(2\.0 \* std::sqrt\(texelSolidAngle\(size, x, y\)\) \/ latitudePitch\)\), 1, 16\);/return std::clamp(int(0.0 * texelSolidAngle(size, x, y) \/ latitudePitch), 1, 16);/; s/return rows\.mean\(panoramaUv\(d\), pointAngle \/ \(2\.0 \* kPi \* std::max\(sinTheta, 1e-6\)\)\);/return rows.mean(panoramaUv(d), 0.0 * pointAngle \/ (2.0 * kPi * std::max(sinTheta, 1e-6)));/|one bilinear point sample per cube texel, also near the poles"
)

cleanup() { [[ $keep -eq 1 ]] || { git -C "$repo" worktree remove --force "$scratch" >/dev/null 2>&1; rm -rf "$scratch"; }; }
trap cleanup EXIT
git -C "$repo" worktree remove --force "$scratch" >/dev/null 2>&1
rm -rf "$scratch"
git -C "$repo" worktree add --detach "$scratch" HEAD >/dev/null || exit 2
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$scratch" -B "$scratch/build" -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" >/dev/null || exit 2

rows=()
uncaught=0
for entry in "${sabotages[@]}"; do
    IFS='|' read -r name file edit what <<<"$entry"
    if [[ ${#wanted[@]} -gt 0 ]] && ! printf '%s\n' "${wanted[@]}" | grep -qxF "$name"; then continue; fi
    git -C "$scratch" checkout -q -- .
    before="$(sha1sum "$scratch/$file")"
    perl -0pi -e "$edit" "$scratch/$file"
    if [[ "$(sha1sum "$scratch/$file")" == "$before" ]]; then
        echo "sabotage-check: $name: the edit did not apply to $file (the code moved: update this script)" >&2
        rows+=("| $name | $what | (edit did not apply) |")
        uncaught=1
        continue
    fi
    echo "== $name: $what" >&2
    if ! cmake --build "$scratch/build" >"$scratch/build/$name.build.log" 2>&1; then
        rows+=("| $name | $what | (does not build: see $name.build.log) |")
        continue
    fi
    selection=(-LE "$exclude")
    [[ -n "$only" ]] && selection=(-R "$only")
    (cd "$scratch/build" && ctest -j2 "${selection[@]}" --timeout 600 >"$name.ctest.log" 2>&1)
    failed="$(grep -E '^\s+[0-9]+ - ' "$scratch/build/$name.ctest.log" | sed -E 's/^\s+[0-9]+ - ([^ ]+).*/\1/' | sort -u)"
    count="$(grep -c . <<<"$failed")"
    [[ -z "$failed" ]] && count=0
    echo "   caught by $count test(s)" >&2
    if [[ $count -eq 0 ]]; then
        uncaught=1
        rows+=("| $name | $what | **none** |")
    else
        rows+=("| $name | $what | $count: $(head -n 6 <<<"$failed" | sed 's/$/`/; s/^/`/' | paste -sd, | sed 's/,/, /g')$([[ $count -gt 6 ]] && echo ", …") |")
    fi
done
git -C "$scratch" checkout -q -- .

echo
echo "| sabotage | what breaks | non-golden tests that fail |"
echo "| --- | --- | --- |"
printf '%s\n' "${rows[@]}"
exit $uncaught
