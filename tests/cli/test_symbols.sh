# tests/cli/test_symbols.sh - every symbol build/libmechanim.a exports (global and defined, as nm
# lists it) carries its module's prefix, so the library cannot clash with another one linked
# beside it (libinih's ini_parse, say) and a reader can tell from a name which file defines it.
# The prefix of an object is its file's name (expr.o: expr or expr_*; sys_kepler.o: sys_kepler
# or sys_kepler_*); the table in patterns() names the objects that use another one.
. tests/cli/lib.sh

LIB=build/libmechanim.a

# patterns OBJECT: the glob patterns the object's exported names must match: by default its
# file's name, alone or followed by _ and more; the table names the objects that differ.
patterns() {
    stem=${1%.o}
    case "$1" in
    ini.o) echo 'inifile_*' ;;                     # IniFile; ini_* are libinih's and others'
    symbolic.o) echo 'sym_*' ;;                    # the symbolic algebra's short prefix
    group_*.o) echo 'system_group_*' ;;            # the group lists that system.c walks
    golden_*.o) echo 'golden_*' ;;                 # the parts of the golden module (golden.h)
    glctx_*.o | sink_*.o) echo "${stem%%_*}_*" ;;  # a table's instances: glctx_egl, sink_mp4
    load_*.o) echo 'load_*' ;;                     # the scene's section loaders (loader.h)
    *) echo "$stem" "${stem}_*" ;;
    esac
}

if [ ! -f "$LIB" ]; then
    bad "symbols: $LIB exists (run make first)"
    exit 0
fi
if ! command -v nm > /dev/null 2>&1; then
    bad "symbols: nm is installed (binutils)"
    exit 0
fi

# "object symbol" for every global defined symbol
nm -g --defined-only "$LIB" 2> /dev/null | awk '
    /:$/ { obj = substr($0, 1, length($0) - 1); next }
    NF == 3 { print obj, $3 }' > "$TMP/syms"
check "symbols: nm lists the library's exports" test -s "$TMP/syms"

# allowed OBJECT SYMBOL: whether the object may export the symbol.
allowed() {
    set -f # the patterns split into words but must not expand against files
    for p in $(patterns "$1"); do
        # shellcheck disable=SC2254 # $p is a glob pattern on purpose
        case "$2" in $p) set +f; return 0 ;; esac
    done
    set +f
    return 1
}

offenders=""
n=0
while read -r obj sym; do
    n=$((n + 1))
    allowed "$obj" "$sym" || offenders="$offenders $obj:$sym"
done < "$TMP/syms"
if [ -z "$offenders" ]; then
    ok "symbols: all $n exported symbols carry their module's prefix"
else
    bad "symbols: exported without their module's prefix:$offenders"
fi

# the rule itself: a file's own prefix and the table pass, anything else fails
check "symbols: expr.o may export expr_parse" allowed expr.o expr_parse
check "symbols: ini.o may export inifile_parse" allowed ini.o inifile_parse
check "symbols: ini.o may not export ini_parse" eval '! allowed ini.o ini_parse'
check "symbols: expr.o may not export exprfmt_text" eval '! allowed expr.o exprfmt_text'
