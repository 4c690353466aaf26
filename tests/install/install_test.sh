#!/usr/bin/env bash
# Installs the build into a DESTDIR (prefix /usr and /usr/local) and checks the files, then builds
# the Debian package and checks that every shared library the binary links is declared.
#   install_test.sh BUILD_DIR SCRATCH_DIR
set -euo pipefail
build="$1" scratch="$2"
fail() { echo "install test FAILED: $*" >&2; exit 1; }
rm -rf "$scratch" && mkdir -p "$scratch"

# --- cmake --install ---------------------------------------------------------------------------
DESTDIR="$scratch/usr-root" cmake --install "$build" --prefix /usr >/dev/null
root="$scratch/usr-root/usr"
for f in bin/pbrender share/man/man1/pbrender.1.gz share/bash-completion/completions/pbrender \
         share/zsh/vendor-completions/_pbrender; do
    [[ -s "$root/$f" ]] || fail "missing $f"
done
DESTDIR="$scratch/local-root" cmake --install "$build" --prefix /usr/local >/dev/null
[[ -s "$scratch/local-root/usr/local/share/zsh/site-functions/_pbrender" ]] || fail "zsh completion not in site-functions"
"$root/bin/pbrender" --version | grep -q '^pbrender ' || fail "installed binary does not run"

# The man page documents every option of every subcommand's --help.
gzip -dc "$root/share/man/man1/pbrender.1.gz" >"$scratch/pbrender.1"
if command -v groff >/dev/null; then
    warnings="$(groff -man -Tutf8 -ww -z "$scratch/pbrender.1" 2>&1)"
    [[ -z "$warnings" ]] || fail "groff warnings: $warnings"
fi
man_text="$(sed 's/\\-/-/g' "$scratch/pbrender.1")"
for sub in render info compare validate cache completion; do
    grep -q "pbrender $sub" <<<"$man_text" || fail "man page lacks the $sub command"
    for opt in $("$root/bin/pbrender" "$sub" --help | grep -oE -- '--[a-z][a-z0-9-]+' | sort -u); do
        grep -qF -- "$opt" <<<"$man_text" || fail "man page lacks $sub $opt"
    done
done

# The bash completion completes subcommands, options and enum values.
complete_words() {
    bash -c 'source "$1"; shift; COMP_WORDS=("$@"); COMP_CWORD=$((${#COMP_WORDS[@]} - 1)); _pbrender; echo "${COMPREPLY[*]}"' \
        _ "$root/share/bash-completion/completions/pbrender" "$@"
}
[[ "$(complete_words pbrender comp)" == *compare* ]] || fail "bash: subcommand"
[[ "$(complete_words pbrender render --tone)" == "--tonemap" ]] || fail "bash: option"
[[ "$(complete_words pbrender render --tonemap a)" == "aces" ]] || fail "bash: enum value"
[[ "$(complete_words pbrender compare --warn-t)" == "--warn-threshold" ]] || fail "bash: compare option"
if command -v zsh >/dev/null; then
    zsh -n "$root/share/zsh/vendor-completions/_pbrender" || fail "zsh completion does not parse"
    [[ "$(zsh -c "fpath=('$root/share/zsh/vendor-completions' \$fpath); autoload -U _pbrender; print \${+functions[_pbrender]}")" == 1 ]] ||
        fail "zsh completion does not load"
else
    echo "note: zsh not installed, its completion was not parsed"
fi

# --- the Debian package ------------------------------------------------------------------------
(cd "$scratch" && cpack -G DEB --config "$build/CPackConfig.cmake" -B "$scratch/deb" >/dev/null)
deb="$(ls "$scratch"/deb/pbrender_*.deb)"
depends="$(dpkg-deb -f "$deb" Depends)"
[[ "$depends" == *"mesa-vulkan-drivers | vulkan-icd"* ]] || fail "no Vulkan driver declared: $depends"
dpkg-deb -c "$deb" >"$scratch/contents.txt"
grep -q './usr/share/man/man1/pbrender.1.gz' "$scratch/contents.txt" || fail "man page not packaged"
for module in pbrender-oiio.so pbrender-embree.so; do
    grep -q "./usr/lib/pbrender/$module" "$scratch/contents.txt" || fail "$module not packaged"
done
dpkg-deb -x "$deb" "$scratch/deb-root"
# Every library the binary links directly comes from a package named in Depends.
libraries="$(ldconfig -p)"
for soname in $(objdump -p "$scratch/deb-root/usr/bin/pbrender" | awk '/NEEDED/ {print $2}'); do
    path="$(awk -v s="$soname" '$1 == s {print $NF; exit}' <<<"$libraries")"
    [[ -n "$path" ]] || fail "cannot resolve $soname"
    owners="$(dpkg -S "$(readlink -f "$path")" 2>/dev/null || dpkg -S "$path" 2>/dev/null || true)"
    package="$(sed -n '1s/:.*//p' <<<"$owners")"
    [[ -n "$package" ]] || fail "no package owns $path"
    [[ "$depends" == *"$package"* ]] || fail "$soname is in $package, which Depends does not name: $depends"
done
echo "install test passed: $(basename "$deb"), Depends: $depends"
