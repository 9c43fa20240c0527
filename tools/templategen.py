#!/usr/bin/env python3
"""Writes the generic PDE template expressions (expressions/templates/generic/*.curves).

A template expression is 28 curves bounding 8 PDE patches (docs/pde.md has the layout):
  curves  0-12  the top chain, open curves from the face's right to its left, top to bottom:
                forehead [0 1 2 3], brows [3 4 5 6], nose and cheeks [6 7 8 9],
                upper lip [9 10 11 12] (12 is the upper lip's edge of the mouth line)
  curves 13-19  the bottom chain: lower lip [13 14 15 16] (13 the lower lip's edge of the mouth
                line), chin [16 17 18 19]
  curves 20-23  loops round the left eye, the lid opening first; 24-27 round the right eye
Neighbouring patches of a chain share a curve, so they join without a crack; the two chains meet
only at the mouth line, which opens.

The neutral face is sampled from a smooth generic head (metres; +x the face's left, +y up, +z
forward); every other expression moves the neutral curves with a few analytic motions (jaw, lip
width, rounding, corners, brows, lids), the way Gonzalez Castro et al. make expressions by
transforming regions of the neutral curves. Run: tools/templategen.py [DIR]
"""
import math
import os
import sys

M = 33          # samples per curve
A, B, C = 0.085, 0.13, 0.095   # head half-width, half-height, depth


def surface_z(x, y):
    """The generic face: an ellipsoid front with a nose, lips, brow ridge and eye sockets."""
    r = 1.0 - (x / A) ** 2 - (y / B) ** 2
    z = C * math.sqrt(max(r, 0.05))
    z += 0.022 * math.exp(-((x / 0.011) ** 2 + ((y + 0.012) / 0.022) ** 2))   # nose
    z += 0.006 * math.exp(-((x / 0.03) ** 2 + ((y + 0.052) / 0.012) ** 2))    # lips
    z += 0.004 * math.exp(-(((y - 0.036) / 0.01) ** 2)) * math.exp(-((x / 0.06) ** 2))  # brow ridge
    for ex in (0.032, -0.032):                                                  # eye sockets
        z -= 0.006 * math.exp(-(((x - ex) / 0.013) ** 2 + ((y - 0.012) / 0.01) ** 2))
    z += 0.004 * math.exp(-((x / 0.02) ** 2 + ((y + 0.088) / 0.012) ** 2))    # chin
    return z


def open_curve(y, half_width, sag=0.0):
    """An open curve across the face at height y, right end first; sag bends it down at the middle."""
    pts = []
    for j in range(M):
        s = -1.0 + 2.0 * j / (M - 1)
        x = s * half_width
        yy = y - sag * (1.0 - s * s)
        pts.append((x, yy, surface_z(x, yy)))
    return pts


def loop(cx, cy, rx, ry, side):
    """A closed loop round an eye, starting at the outer corner and going over the top."""
    pts = []
    for j in range(M):
        t = 2.0 * math.pi * j / M
        x = cx + side * rx * math.cos(t)
        y = cy + ry * math.sin(t)
        pts.append((x, y, surface_z(x, y) + 0.002))
    return pts


EYE_LOOPS = [(0.011, 0.006), (0.014, 0.009), (0.017, 0.012), (0.021, 0.016)]  # radii, metres


def neutral():
    c = {}
    # the top chain: (height, half width, sag)
    top = [(0.088, 0.040, 0.0), (0.074, 0.055, 0.0), (0.060, 0.066, 0.0), (0.047, 0.068, 0.0),
           (0.039, 0.068, -0.004), (0.031, 0.068, -0.003), (0.022, 0.070, 0.0),
           (0.004, 0.072, 0.0), (-0.014, 0.070, 0.0), (-0.032, 0.062, 0.0),
           (-0.040, 0.046, 0.0), (-0.046, 0.034, 0.0), (-0.052, 0.026, 0.0)]
    for i, (y, w, sag) in enumerate(top):
        c[i] = open_curve(y, w, sag)
    bottom = [(-0.052, 0.026), (-0.059, 0.030), (-0.067, 0.038), (-0.075, 0.048),
              (-0.085, 0.050), (-0.095, 0.044), (-0.104, 0.034)]
    for i, (y, w) in enumerate(bottom):
        c[13 + i] = open_curve(y, w)
    for k, (rx, ry) in enumerate(EYE_LOOPS):
        c[20 + k] = loop(0.032, 0.012, rx, ry, 1)
        c[24 + k] = loop(-0.032, 0.012, rx, ry, -1)
    return c


NAMES = {0: "hairline", 1: "forehead_high", 2: "forehead_low", 3: "over_brows", 4: "brows",
         5: "brow_base", 6: "under_brows", 7: "eye_line", 8: "nose_tip_line", 9: "nose_base",
         10: "philtrum", 11: "upper_lip_top", 12: "mouth_line_top", 13: "mouth_line_bottom",
         14: "lower_lip_bottom", 15: "below_lip", 16: "chin_top", 17: "chin", 18: "chin_low",
         19: "under_chin"}
for k in range(4):
    NAMES[20 + k] = f"eye_l_{k}"
    NAMES[24 + k] = f"eye_r_{k}"

# Feature points on the template: (curve, sample). Open curves run from the face's right (sample
# 0) to its left (sample 32); eye loops start at the outer corner and go over the top.
LANDMARKS = {
    "2.1": (18, 16), "2.2": (12, 16), "2.3": (13, 16), "2.4": (12, 32), "2.5": (12, 0),
    "2.10": (17, 16), "8.1": (11, 16), "8.2": (14, 16), "9.3": (8, 16),
    "4.1": (4, 19), "4.2": (4, 13), "4.5": (4, 29), "4.6": (4, 3),
    "3.7": (20, 0), "3.11": (20, 16), "3.8": (24, 16), "3.12": (24, 0),
}

# The paper's 13 viseme poses and the six expressions as the MPEG-4 visemes and expressions use
# them (one pose serves two visemes: L_N_T_D for DD and nn).
INDEX = [("sil", "neutral"), ("PP", "B_M_P"), ("FF", "F_V"), ("TH", "TH"), ("DD", "L_N_T_D"),
         ("kk", "C_D_G_K"), ("CH", "CH_J_SH"), ("SS", "S_Z"), ("nn", "L_N_T_D"), ("RR", "R"),
         ("aa", "A"), ("E", "E"), ("ih", "EE"), ("oh", "O"), ("ou", "U_W"),
         ("neutral", "neutral"), ("joy", "joy"), ("sadness", "sadness"), ("anger", "anger"),
         ("fear", "fear"), ("disgust", "disgust"), ("surprise", "surprise")]

PATCHES = [  # name, region, a, rows per span, curves
    ("forehead", "forehead", 0.35, 4, (0, 1, 2, 3)),
    ("brows", "brows", 0.25, 4, (3, 4, 5, 6)),
    ("midface", "nose", 0.35, 6, (6, 7, 8, 9)),
    ("upper_lip", "mouth_top", 0.3, 4, (9, 10, 11, 12)),
    ("lower_lip", "mouth_bottom", 0.3, 4, (13, 14, 15, 16)),
    ("chin", "chin", 0.35, 4, (16, 17, 18, 19)),
    ("eye_l", "eye_l", 0.5, 3, (20, 21, 22, 23)),
    ("eye_r", "eye_r", 0.5, 3, (24, 25, 26, 27)),
]

# ---- motions of the neutral curves --------------------------------------------------------------

MOUTH_TOP = range(9, 13)      # weight grows toward the mouth line
MOUTH_BOTTOM = range(13, 20)


def lip_weight(i):
    """How much a curve of a lip patch takes the lip's own motion (1 at the mouth line)."""
    if i in MOUTH_TOP:
        return {9: 0.0, 10: 0.35, 11: 0.75, 12: 1.0}[i]
    if i in (13, 14, 15, 16):
        return {13: 1.0, 14: 0.8, 15: 0.45, 16: 0.15}[i]
    return 0.0


def smoothstep(a, b, x):
    t = min(max((x - a) / (b - a), 0.0), 1.0)
    return t * t * (3 - 2 * t)


def jaw_weight(i):
    return {13: 1.0, 14: 1.0, 15: 1.0, 16: 1.0, 17: 1.0, 18: 1.0, 19: 0.9}.get(i, 0.0)


def move(c, jaw=0.0, top=0.0, bottom=0.0, wide=0.0, round_=0.0, corners=0.0, brows=0.0,
         brows_in=0.0, brows_out=0.0, squeeze=0.0, lids=0.0, lower_lids=0.0, cheeks=0.0, nose=0.0,
         tuck=0.0):
    """Returns moved curves; every motion is linear in its parameter, so motions add. Lengths in
    metres: jaw opens down, top raises the upper lip, bottom lowers the lower lip, wide widens the
    mouth (negative narrows), round_ pushes the lips forward, corners raise the mouth corners,
    brows raise the brows (brows_in only the inner ends, brows_out only the outer ends), squeeze
    draws the inner brows together, lids close the upper lids and lower_lids raise the lower ones
    (metres at the lid opening's middle, negative opens), cheeks lift the cheeks, nose wrinkles
    the nose, tuck draws the lower lip up and back under the upper teeth."""
    out = {}
    for i, pts in c.items():
        moved = []
        for j, (x, y, z) in enumerate(pts):
            dx = dy = dz = 0.0
            lw = lip_weight(i)
            half = max(abs(p[0]) for p in pts) or 1.0
            s = x / half  # -1 .. 1 across a curve
            if i in MOUTH_BOTTOM:
                dy -= jaw * jaw_weight(i)
                dz -= 0.25 * jaw * jaw_weight(i)
                dy -= bottom * lw * (1 - 0.6 * s * s)
                dy += 0.5 * tuck * lw * (1 - 0.5 * s * s)
                dz -= tuck * lw * (1 - 0.5 * s * s)
            if i in MOUTH_TOP:
                dy += top * lw * (1 - 0.6 * s * s)
            if lw > 0:
                dx += wide * lw * s
                dz += round_ * lw * (1 - 0.5 * s * s)
                dx -= 0.45 * round_ * lw * s
                dy += corners * lw * s ** 4
                dx += 0.25 * corners * lw * s
            if i in (3, 4, 5, 6):
                w = {3: 0.8, 4: 1.0, 5: 1.0, 6: 0.5}[i]
                inner = math.exp(-((x / 0.02) ** 2))
                outer = smoothstep(0.012, 0.05, abs(x))
                dy += w * (brows + brows_in * inner + brows_out * outer) * (
                    1.0 if abs(x) > 0.01 else 0.6)
                dx -= w * squeeze * math.copysign(1.0, x) * inner * (abs(x) > 0.004)
            if i in (1, 2):
                dy += 0.3 * (brows + 0.5 * brows_in + 0.5 * brows_out)
            if 20 <= i <= 27:
                k = (i - 20) % 4
                fall = {0: 1.0, 1: 0.6, 2: 0.25, 3: 0.0}[k]
                cy = 0.012
                # the lid opening's loop moves by the whole amount at its middle, fading toward
                # the corners; the outer loops follow less
                up = (y - cy) / EYE_LOOPS[k][1]  # sine of the angle round the loop
                if y > cy:
                    dy -= lids * fall * up
                else:
                    dy -= lower_lids * fall * up
                if k >= 2:
                    dy += 0.3 * (brows + brows_in + brows_out) * (y > cy)
            if i in (7, 8, 9, 10):
                lift = math.exp(-(((abs(x) - 0.038) / 0.018) ** 2))
                dy += cheeks * lift * {7: 0.5, 8: 1.0, 9: 0.8, 10: 0.4}[i]
                dz += 0.3 * cheeks * lift
                if i in (8, 9):
                    dy += nose * math.exp(-((x / 0.015) ** 2))
            moved.append((x + dx, y + dy, z + dz))
        out[i] = moved
    return out


MM = 0.001
VISEMES = {
    # the paper's 13 viseme poses (docs/pde.md relates them to the 15 MPEG-4 visemes), drawn for a
    # cartoon: each keeps a shape of its own at thumbnail size (aa wide open, E and ih spread and
    # less open in turn, O and U_W round and forward, F_V the lower lip up and back under the
    # upper teeth, B_M_P the lips pressed); say --articulation 0.6 makes them subtle
    "A": dict(jaw=14 * MM, top=1.8 * MM, bottom=1.8 * MM, wide=1.0 * MM),
    "B_M_P": dict(top=-1.3 * MM, bottom=-1.5 * MM, round_=1.4 * MM),
    "C_D_G_K": dict(jaw=4.5 * MM, top=0.6 * MM, bottom=0.6 * MM, wide=1.2 * MM),
    "CH_J_SH": dict(jaw=2.5 * MM, top=1.8 * MM, bottom=1.8 * MM, wide=-4 * MM, round_=5 * MM),
    "E": dict(jaw=7 * MM, top=1.4 * MM, bottom=1.4 * MM, wide=4.5 * MM, corners=0.8 * MM),
    "EE": dict(jaw=2.5 * MM, top=1.4 * MM, bottom=1.4 * MM, wide=7 * MM, corners=1.5 * MM),
    "F_V": dict(jaw=1.5 * MM, top=1.6 * MM, bottom=-2.5 * MM, tuck=2.5 * MM),
    "L_N_T_D": dict(jaw=3.5 * MM, top=0.7 * MM, bottom=0.8 * MM, wide=0.8 * MM),
    "O": dict(jaw=9 * MM, top=1.2 * MM, bottom=1.2 * MM, wide=-6 * MM, round_=5 * MM),
    "R": dict(jaw=3 * MM, top=1.0 * MM, bottom=1.0 * MM, wide=-3 * MM, round_=2.5 * MM),
    "S_Z": dict(jaw=1.2 * MM, top=2.0 * MM, bottom=2.0 * MM, wide=3.5 * MM),
    "TH": dict(jaw=4 * MM, top=1.0 * MM, bottom=1.0 * MM),
    "U_W": dict(jaw=3 * MM, top=0.6 * MM, bottom=0.6 * MM, wide=-9 * MM, round_=9 * MM),
}

# ---- the Facial Action Coding System's action units as motions of the template --------------
# Each AU at full intensity (FACS "E", intensity 1 here) as motions of move(); docs/expressions.md
# has the table with the FAPs each one becomes after retargeting. templategen writes each AU alone
# as AU<n>.curves (not in index.txt) so that tests can retarget it and check its direction.
ACTION_UNITS = {
    1: ("inner brow raiser", dict(brows_in=11 * MM)),
    2: ("outer brow raiser", dict(brows_out=10 * MM)),
    4: ("brow lowerer", dict(brows=-4 * MM, brows_in=-6 * MM, squeeze=6 * MM)),
    5: ("upper lid raiser", dict(lids=-2.5 * MM)),
    6: ("cheek raiser", dict(cheeks=3 * MM, lower_lids=3 * MM)),
    7: ("lid tightener", dict(lower_lids=3.5 * MM, lids=1 * MM)),
    9: ("nose wrinkler", dict(nose=3 * MM, brows_in=-2 * MM, top=1 * MM, cheeks=1 * MM,
                              lower_lids=2 * MM)),
    10: ("upper lip raiser", dict(top=3.5 * MM)),
    12: ("lip corner puller", dict(corners=6 * MM, wide=5.5 * MM)),
    15: ("lip corner depressor", dict(corners=-5 * MM, wide=-0.5 * MM)),
    17: ("chin raiser", dict(bottom=-2.6 * MM, round_=1.0 * MM, corners=-3 * MM)),
    20: ("lip stretcher", dict(wide=5 * MM, corners=-1 * MM)),
    23: ("lip tightener", dict(top=-0.9 * MM, bottom=-0.9 * MM, wide=-1.5 * MM)),
    25: ("lips part", dict(jaw=2 * MM, top=1.5 * MM, bottom=2 * MM)),
    26: ("jaw drop", dict(jaw=10 * MM, top=0.8 * MM, bottom=0.8 * MM)),
}

# The six MPEG-4 expressions as their EMFACS prototypes: AU -> intensity (1 = FACS E). The
# intensities are chosen so that every FAP reaches at least the upper half of the MPEG-4
# archetypal profiles (Raouzaiou et al. 2002) on the bundled faces; CARTOON scales the whole
# expression beyond a real face's, as a cartoon's are (CharToon; Ruttkay et al.). The run-time
# mood intensity (say/play/chat --intensity, 0..1.5, default 1.2) scales the sets again.
CARTOON = 1.3
EMOTIONS = {
    "joy": {6: 1.0, 12: 1.0, 25: 0.8},  # + 25: the open smile cartoons draw
    "sadness": {1: 1.4, 4: 0.4, 15: 1.0},
    "anger": {4: 1.2, 5: 0.6, 7: 0.8, 17: 0.8, 23: 1.0},  # EMFACS' 4+5+7+17+23: the pout
    "fear": {1: 1.0, 2: 0.8, 4: 0.5, 5: 1.0, 20: 0.9, 26: 0.5},
    "disgust": {9: 1.0, 10: 1.0, 15: 0.8},
    "surprise": {1: 0.65, 2: 0.65, 5: 1.0, 26: 1.42},  # brows under the hair; olli's jaw (579) reaches 569
}


def combined(aus, scale=1.0):
    """The motion parameters of AUs at intensities {au: intensity}, summed (motions are linear)."""
    out = {}
    for au, intensity in aus.items():
        for k, v in ACTION_UNITS[au][1].items():
            out[k] = out.get(k, 0.0) + scale * intensity * v
    return out


POSES = dict(VISEMES)
for _name, _aus in EMOTIONS.items():
    POSES[_name] = combined(_aus, CARTOON)


def write(folder, name, curves):
    with open(os.path.join(folder, name + ".curves"), "w") as out:
        out.write(f"# toonface PDE template expression, written by tools/templategen.py\n")
        out.write("toonface-curves 1\n")
        out.write(f"expression {name}\nsamples {M}\n")
        for i in sorted(curves):
            kind = "closed" if i >= 20 else "open"
            out.write(f"curve {i} {kind} {NAMES[i]}\n")
            for x, y, z in curves[i]:
                out.write(f"  {x:.7f} {y:.7f} {z:.7f}\n")
        for name_, region, a, rows, ids in PATCHES:
            out.write(f"patch {name_} region {region} a {a} rows {rows} curves "
                      + " ".join(str(i) for i in ids) + "\n")
        for fp, (curve, sample) in LANDMARKS.items():
            out.write(f"landmark {fp} curve {curve} sample {sample}\n")


if __name__ == "__main__":
    folder = sys.argv[1] if len(sys.argv) > 1 else "expressions/templates/generic"
    os.makedirs(folder, exist_ok=True)
    base = neutral()
    write(folder, "neutral", base)
    for name, motion in POSES.items():
        write(folder, name, move(base, **motion))
    for au in ACTION_UNITS:
        write(folder, f"AU{au}", move(base, **combined({au: 1.0})))
    with open(os.path.join(folder, "index.txt"), "w") as out:
        out.write("# MPEG-4 viseme or expression -> the template expression that makes it\n")
        for target, pose in INDEX:
            out.write(f"{target} {pose}\n")
