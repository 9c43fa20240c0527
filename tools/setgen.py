#!/usr/bin/env python3
"""Writes the hand-made generic viseme and emotion FAP sets (expressions/sets/generic/*.expr).

Each pose is written down below by FAP name, in FAPU (MNS, MW, ENS, ES, IRISD: 1/1024 of the
face's distance; AU: 1e-5 rad). The outer-lip FAPs (51-60) follow the inner ones unless a pose
names them. These serve the speech and mood layers until the PDE path (issue 9) replaces them with
sets retargeted per face. Run: tools/setgen.py expressions/sets/generic
"""
import os
import sys

FAPS = """viseme expression open_jaw lower_t_midlip raise_b_midlip stretch_l_cornerlip
stretch_r_cornerlip lower_t_lip_lm lower_t_lip_rm raise_b_lip_lm raise_b_lip_rm raise_l_cornerlip
raise_r_cornerlip thrust_jaw shift_jaw push_b_lip push_t_lip depress_chin close_t_l_eyelid
close_t_r_eyelid close_b_l_eyelid close_b_r_eyelid yaw_l_eyeball yaw_r_eyeball pitch_l_eyeball
pitch_r_eyeball thrust_l_eyeball thrust_r_eyeball dilate_l_pupil dilate_r_pupil raise_l_i_eyebrow
raise_r_i_eyebrow raise_l_m_eyebrow raise_r_m_eyebrow raise_l_o_eyebrow raise_r_o_eyebrow
squeeze_l_eyebrow squeeze_r_eyebrow puff_l_cheek puff_r_cheek lift_l_cheek lift_r_cheek
shift_tongue_tip raise_tongue_tip thrust_tongue_tip raise_tongue tongue_roll head_pitch head_yaw
head_roll lower_t_midlip_o raise_b_midlip_o stretch_l_cornerlip_o stretch_r_cornerlip_o
lower_t_lip_lm_o lower_t_lip_rm_o raise_b_lip_lm_o raise_b_lip_rm_o raise_l_cornerlip_o
raise_r_cornerlip_o stretch_l_nose stretch_r_nose raise_nose bend_nose raise_l_ear raise_r_ear
pull_l_ear pull_r_ear""".split()
assert len(FAPS) == 68


def lips(top=0, bottom=0, wide=0, corner_up=0, push=0):
    """The inner lips: top lip down, bottom lip up, corners out and up, both lips forward."""
    return {
        "lower_t_midlip": top, "lower_t_lip_lm": round(top * 0.8), "lower_t_lip_rm": round(top * 0.8),
        "raise_b_midlip": bottom, "raise_b_lip_lm": round(bottom * 0.8),
        "raise_b_lip_rm": round(bottom * 0.8),
        "stretch_l_cornerlip": wide, "stretch_r_cornerlip": wide,
        "raise_l_cornerlip": corner_up, "raise_r_cornerlip": corner_up,
        "push_t_lip": push, "push_b_lip": push,
    }


def both(name, value):
    """A left/right pair: name has {s} where l or r goes."""
    return {name.format(s="l"): value, name.format(s="r"): value}


def merge(*parts):
    out = {}
    for p in parts:
        out.update(p)
    return out


# MPEG-4 visemes 0-14 (ISO/IEC 14496-2 Annex C, table C-2), by their Oculus names.
VISEMES = [
    ("sil", {}),
    ("PP", merge(lips(top=90, bottom=110, push=60))),  # p b m: lips pressed together
    ("FF", merge({"open_jaw": 110}, lips(top=-90, bottom=150), {"push_b_lip": -120})),  # f v
    ("TH", merge({"open_jaw": 220, "thrust_tongue_tip": 320, "raise_tongue_tip": 120},
                 lips(top=-80, bottom=-70))),  # T D: tongue between the teeth
    ("DD", merge({"open_jaw": 200, "raise_tongue_tip": 300}, lips(top=-70, bottom=-80, wide=40))),  # t d
    ("kk", merge({"open_jaw": 280, "raise_tongue": 220}, lips(top=-70, bottom=-100, wide=60))),  # k g
    ("CH", merge({"open_jaw": 160}, lips(top=-120, bottom=-120, wide=-160, push=260))),  # tS dZ S
    ("SS", merge({"open_jaw": 70}, lips(top=-120, bottom=-130, wide=130))),  # s z: teeth shown
    ("nn", merge({"open_jaw": 190, "raise_tongue_tip": 280}, lips(top=-60, bottom=-70))),  # n l
    ("RR", merge({"open_jaw": 200}, lips(top=-90, bottom=-90, wide=-130, push=160))),  # r
    ("aa", merge({"open_jaw": 800}, lips(top=-120, bottom=-140, wide=60))),  # A:
    ("E", merge({"open_jaw": 480}, lips(top=-110, bottom=-110, wide=220, corner_up=50))),  # e
    ("ih", merge({"open_jaw": 250}, lips(top=-100, bottom=-100, wide=300, corner_up=60))),  # I
    ("oh", merge({"open_jaw": 600}, lips(top=-100, bottom=-100, wide=-260, push=220))),  # Q
    ("ou", merge({"open_jaw": 280}, lips(top=-60, bottom=-60, wide=-360, push=340))),  # U
]

# MPEG-4 expressions 0-6 (table C-3) at full intensity.
EMOTIONS = [
    ("neutral", {}),
    ("joy", merge({"open_jaw": 110}, lips(top=-30, wide=260, corner_up=360), both("lift_{s}_cheek", 320),
                  both("close_b_{s}_eyelid", 220), both("raise_{s}_m_eyebrow", 60),
                  both("raise_{s}_o_eyebrow", 40))),
    ("sadness", merge(lips(bottom=50, corner_up=-260), {"depress_chin": 120},
                      both("raise_{s}_i_eyebrow", 180), both("raise_{s}_m_eyebrow", 40),
                      both("raise_{s}_o_eyebrow", -90), both("close_t_{s}_eyelid", 260))),
    ("anger", merge(lips(top=70, bottom=70, wide=-30, corner_up=-90), both("raise_{s}_i_eyebrow", -260),
                    both("raise_{s}_m_eyebrow", -160), both("raise_{s}_o_eyebrow", 40),
                    both("squeeze_{s}_eyebrow", 160), both("close_t_{s}_eyelid", -120),
                    both("close_b_{s}_eyelid", 160), both("stretch_{s}_nose", 110))),
    ("fear", merge({"open_jaw": 200}, lips(top=-40, bottom=-50, wide=160, corner_up=-110),
                   both("raise_{s}_i_eyebrow", 220), both("raise_{s}_m_eyebrow", 150),
                   both("raise_{s}_o_eyebrow", 100), both("squeeze_{s}_eyebrow", 110),
                   both("close_t_{s}_eyelid", -260))),
    ("disgust", merge({"open_jaw": 60}, lips(top=-200, bottom=60, wide=-20, corner_up=-150),
                      {"lower_t_midlip_o": -260, "lower_t_lip_lm_o": -220, "lower_t_lip_rm_o": -220,
                       "raise_nose": 150}, both("stretch_{s}_nose", 90),
                      both("raise_{s}_i_eyebrow", -130), both("close_b_{s}_eyelid", 220))),
    ("surprise", merge({"open_jaw": 460}, lips(top=-80, bottom=-40, wide=-80),
                       both("raise_{s}_i_eyebrow", 220), both("raise_{s}_m_eyebrow", 230),
                       both("raise_{s}_o_eyebrow", 200), both("close_t_{s}_eyelid", -300))),
]

OUTER = {  # inner-lip FAP -> its outer-lip twin
    "lower_t_midlip": "lower_t_midlip_o", "raise_b_midlip": "raise_b_midlip_o",
    "stretch_l_cornerlip": "stretch_l_cornerlip_o", "stretch_r_cornerlip": "stretch_r_cornerlip_o",
    "lower_t_lip_lm": "lower_t_lip_lm_o", "lower_t_lip_rm": "lower_t_lip_rm_o",
    "raise_b_lip_lm": "raise_b_lip_lm_o", "raise_b_lip_rm": "raise_b_lip_rm_o",
    "raise_l_cornerlip": "raise_l_cornerlip_o", "raise_r_cornerlip": "raise_r_cornerlip_o",
}


def line(pose):
    values = dict(pose)
    for inner, outer in OUTER.items():
        if inner in values and outer not in values:
            values[outer] = values[inner]
    unknown = set(values) - set(FAPS)
    assert not unknown, unknown
    return " ".join(str(values.get(f, 0)) for f in FAPS)


def write(path, title, poses):
    with open(path, "w") as out:
        out.write(f"# {title}\n# hand-made, written by tools/setgen.py; 68 values per line in FAPU\n")
        for name, pose in poses:
            out.write(f"{line(pose)}  # {name}\n")


if __name__ == "__main__":
    folder = sys.argv[1] if len(sys.argv) > 1 else "expressions/sets/generic"
    os.makedirs(folder, exist_ok=True)
    write(os.path.join(folder, "visemes.expr"), "the 15 MPEG-4 visemes, 0 (sil) to 14 (ou)", VISEMES)
    write(os.path.join(folder, "emotions.expr"), "neutral and the six MPEG-4 expressions", EMOTIONS)
