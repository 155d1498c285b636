# msspice modes against CalculiX on the same mesh: the microspeaker on an
# all-quadrangle mesh (nsec=8 ndome=4 nroll=8 ncoil=4, the default mesh
# until the default put three elements on the film's bending wave at
# 20 kHz) is exported with `msspice modes --inp`, the .inp is checked (SI units, a
# shell section and material per region, the rim and coil boundary sets),
# CalculiX (ccx) solves its *FREQUENCY step, and the first 10
# eigenfrequencies of both are compared as sorted lists.
#
# CalculiX expands each S4 shell into one layer of 8-node bricks (its .frd
# shows element type 1; presumably C3D8I). At that mesh (nsec=8),
# with a 29 um film and 0.4-1.5 mm elements, that brick layer is much
# stiffer than the shell. The piston mode differs by about 10 %, and by 3 %
# at nsec=12. msspice's piston mode is within 1 % of its own converged
# value already at nsec=8 (docs/fea-benchmarks.md has the mesh study).
# So that and the nsec=12 mesh are compared and printed, and the 1 %
# gate is on a mesh fine enough for both discretisations (nsec=24 ndome=12
# nroll=24 ncoil=12).
#
# Both sides compute 16 modes and the first 10 are compared: the last
# requested mode of a degenerate pair can be missed by an eigensolver
# (CalculiX does so at the nsec=24 mesh when asked for exactly 10).
set -e
if ! command -v ccx > /dev/null 2>&1; then
    echo "skip: ccx (CalculiX, Debian package calculix-ccx) is not installed"
    exit 0
fi
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
export MSSPICE_CACHE="$t/cache"
fine="nsec=24 ndome=12 nroll=24 ncoil=12"

# $1 = job name, $2 = extra model keys: writes $t/$1.inp, $t/$1.ms, $t/$1.ccx
solve() {
    printf 'calculix comparison\n.model dia shell63 (ncorr=0 %s)\n.end\n' "$2" > "$t/$1.cir"
    $MSSPICE modes "$t/$1.cir" -n 16 --inp "$t/$1.inp" > "$t/$1.csv" 2> "$t/$1.err"
    tail -n +2 "$t/$1.csv" | cut -d, -f2 | sort -g | head -10 > "$t/$1.ms"
    (cd "$t" && ccx -i "$1" > "$1.log" 2>&1) || { echo "FAIL: ccx -i $1 exited non-zero"; tail -20 "$t/$1.log"; exit 1; }
    if grep -q '\*ERROR' "$t/$1.log"; then echo "FAIL: ccx $1:"; grep -A3 '\*ERROR' "$t/$1.log"; exit 1; fi
    awk '/E I G E N V A L U E   O U T P U T/ { on = 1; next }
         on && /P A R T I C I P A T I O N/ { exit }
         on && NF == 5 && $1 ~ /^[0-9]+$/ { print $4 + 0 }' "$t/$1.dat" | sort -g | head -10 > "$t/$1.ccx"
    [ "$(wc -l < "$t/$1.ms")" -eq 10 ] || { echo "FAIL: msspice $1: fewer than 10 modes"; cat "$t/$1.err"; exit 1; }
    [ "$(wc -l < "$t/$1.ccx")" -eq 10 ] || { echo "FAIL: ccx $1: fewer than 10 eigenfrequencies in $1.dat"; exit 1; }
}

# $1 = job name, $2 = tolerance (fraction) or "report": prints the table;
# fails when a mode differs by more than the tolerance
compare() {
    echo "$1 ($(sed -n 's/^\*\* msspice shell63 model dia: //p' "$t/$1.inp")):"
    paste -d' ' "$t/$1.ms" "$t/$1.ccx" | awk -v tol="$2" '
        { d = ($1 - $2) / $2; a = d < 0 ? -d : d; if (a > worst) worst = a
          printf "  mode %2d  msspice %10.2f Hz  ccx %10.2f Hz  %+7.3f %%\n", NR, $1, $2, 100 * d }
        END { printf "  largest difference %.3f %%", 100 * worst
              if (tol == "report") { print " (reported, not gated)"; exit 0 }
              if (worst > tol + 0) { printf " > %g %%\n", 100 * tol; exit 1 }
              printf " <= %g %%\n", 100 * tol }' || { echo "FAIL: $1: msspice and ccx differ by more than $2"; exit 1; }
}

# ---- the default microspeaker and its .inp -------------------------------
solve d "nsec=8 ndome=4 nroll=8 ncoil=4"
awk '
    function fail(m) { print "FAIL: .inp: " m; bad = 1; exit 1 }
    /^\*/ { sec = toupper($0) }
    /^\*\*/ { next }
    /^\*ELEMENT/ { split($0, a, "ELSET="); es = a[2] }
    /^\*ELSET/ { split($0, a, "ELSET="); es = a[2]; next }
    /^\*MATERIAL/ { split($0, a, "NAME="); mat = a[2]; next }
    /^\*SHELL SECTION/ { split($0, a, "ELSET="); split(a[2], b, ","); ss = b[1]; split($0, a, "MATERIAL="); smat[ss] = a[2]; next }
    /^\*FREQUENCY/ { getline; nfreq = $1 + 0; next }
    /^\*/ { next }
    sec ~ /^\*NODE/ { n = split($0, v, ","); id = v[1] + 0; x[id] = v[2]; y[id] = v[3]; z[id] = v[4]; nn++ }
    sec ~ /^\*ELEMENT/ { n = split($0, v, ","); e = v[1] + 0; reg[e] = es; for (k = 2; k <= n; k++) conn[e, k - 1] = v[k] + 0; nv[e] = n - 1; ne++ }
    sec ~ /^\*ELSET/ { n = split($0, v, ","); for (k = 1; k <= n; k++) if (v[k] ~ /[0-9]/) inset[es, v[k] + 0] = 1 }
    sec ~ /^\*ELASTIC/ { split($0, v, ","); E[mat] = v[1] + 0; nu[mat] = v[2] + 0 }
    sec ~ /^\*DENSITY/ { rho[mat] = $1 + 0 }
    sec ~ /^\*SHELL SECTION/ { th[ss] = $1 + 0 }
    sec ~ /^\*BOUNDARY/ { split($0, v, ","); if (v[2] + 0 != v[3] + 0) fail("boundary range " $0); fix[v[1] + 0, v[2] + 0] = 1; nfix++ }
    function near(a, b) { return (a - b) < 1e-9 * (b < 0 ? -b : b) + 1e-15 && (b - a) < 1e-9 * (b < 0 ? -b : b) + 1e-15 }
    END {
        if (bad) exit 1
        # SI units: metres (outer radius 7.8 mm, dome 0.5 mm high, coil 1 mm long)
        rmax = 0; zmin = 0; zmax = 0
        for (i in x) { r = sqrt(x[i] ^ 2 + y[i] ^ 2); if (r > rmax) rmax = r; if (z[i] < zmin) zmin = z[i]; if (z[i] > zmax) zmax = z[i] }
        if (!near(rmax, 7.8e-3)) fail("outer radius " rmax " m, not 7.8e-3")
        if (!near(zmin, -1e-3)) fail("coil bottom at z = " zmin " m, not -1e-3")
        if (!near(zmax, 5e-4)) fail("dome top at z = " zmax " m, not 5e-4")
        # regions: R0 = film (dome + roll), R1 = coil; each with its material and thickness
        if (!(smat["R0"] == "M0" && smat["R1"] == "M1")) fail("shell sections do not map R0->M0, R1->M1")
        if (!(near(th["R0"], 29e-6) && near(th["R1"], 0.15e-3))) fail("thickness R0 " th["R0"] ", R1 " th["R1"])
        if (!(near(E["M0"], 3.35e9) && near(nu["M0"], 0.36) && near(rho["M0"], 1270))) fail("film material")
        if (!(near(E["M1"], 40e9) && near(nu["M1"], 0.3) && near(rho["M1"], 6000))) fail("coil material")
        nr0 = nr1 = 0
        for (e in nv) {
            if (nv[e] != 4) fail("element " e " has " nv[e] " nodes")
            if (!inset[reg[e] == "R1Q" ? "R1" : "R0", e]) fail("element " e " is not in its region ELSET")
            coil = 1
            for (k = 1; k <= 4; k++) { i = conn[e, k]; if (!near(sqrt(x[i] ^ 2 + y[i] ^ 2), 4.8e-3) || z[i] > 1e-12) coil = 0 }
            if (reg[e] == "R1Q") { nr1++; if (!coil) fail("R1 element " e " is not on the coil cylinder") }
            else if (reg[e] == "R0Q") { nr0++; if (coil) fail("R0 element " e " lies on the coil cylinder") }
            else fail("element " e " in ELSET " reg[e])
        }
        if (nr1 != 4 * 8 * 4) fail(nr1 " coil elements, not 128 (nsec=8, ncoil=4)")
        # boundaries: the rim (r = 7.8 mm) clamped, the coil (r = 4.8 mm, z <= 0) fixed in X and Y, nothing else
        nrim = ncoil = 0
        for (i in x) {
            r = sqrt(x[i] ^ 2 + y[i] ^ 2)
            rim = near(r, 7.8e-3); cl = near(r, 4.8e-3) && z[i] <= 1e-12
            nrim += rim; ncoil += cl
            for (d = 1; d <= 6; d++) {
                want = rim || (cl && d <= 2)
                if (want && !fix[i, d]) fail("node " i " (r=" r ", z=" z[i] ") lacks DOF " d " fixed")
                if (!want && fix[i, d]) fail("node " i " (r=" r ", z=" z[i] ") has DOF " d " fixed")
            }
        }
        if (nrim != 32 || ncoil != 5 * 32) fail(nrim " rim nodes, " ncoil " coil nodes (want 32, 160)")
        if (nfix != 6 * nrim + 2 * ncoil) fail(nfix " boundary lines")
        if (nfreq != 16) fail("*FREQUENCY asks for " nfreq " modes, not 16")
        printf ".inp: %d nodes, %d S4 elements (R0 %d, R1 %d), %d constrained DOFs, %d free\n", nn, ne, nr0, nr1, nfix, 6 * nn - nfix
    }' "$t/d.inp"
compare d report

# ---- finer meshes ----------------------------------------------------------
solve f "nsec=12 ndome=6 nroll=12 ncoil=6"
compare f report
solve g "$fine"
compare g 0.01
echo pass
