#!/usr/bin/env python3
"""Generate Marionette's H-Anim templates (resources/hanim/*.json) from the shared H-Anim data.

Input:  <shared>/data/hanim/{loa1,loa2,loa3,loa4_names,rom_defaults,sites_end_effectors}.json
        (see that folder's SOURCES.md for where every value comes from).
Output: resources/hanim/{loa1,loa2,loa3,paper14,names}.json in Marionette's template format
        (documented in docs/hanim.md), each recording the input files and their SHA-256.

The generated files are committed, so the build never needs the shared folder; re-run this
script when the data changes. `--check` regenerates in memory and fails when a committed file
differs (CI can use it when the shared folder is present).

Python 3 standard library only. The output is deterministic (no timestamps).
"""

import argparse
import hashlib
import json
import math
import os
import sys

FORMAT = "marionette-hanim-template"
FORMAT_VERSION = 1
INPUT_FILES = ["loa1.json", "loa2.json", "loa3.json", "loa4_names.json", "rom_defaults.json",
               "sites_end_effectors.json", "SOURCES.md"]
AXES = "xyz"

# --- Joint centres ---------------------------------------------------------------------------
# Rule (docs/hanim.md, "Joint centres"): the published Annex A / X3DUOM `center`; where it is
# null or flagged "suspect" by the data, the Web3D LOA3 example value `center_symmetric`.


def pick_center(joint):
    flags = joint.get("flags") or []
    suspect = any(f.lower().startswith("suspect") for f in flags)
    if joint["center"] is not None and not suspect:
        return joint["center"], joint["center_source"]
    why = "suspect X3DUOM value" if suspect else "no X3DUOM value"
    return joint["center_symmetric"], "WEB3D_LOA3 center_symmetric (%s)" % why


# --- Range of motion -------------------------------------------------------------------------
# rom_defaults.json names joints by family; this maps each family (first word of its "joint"
# key) to the H-Anim 2.0 base names it covers (the side prefix comes from per_side).
ROM_FAMILIES = {
    "hip": ["hip"],
    "knee": ["knee"],
    "talocrural": ["talocrural"],
    "tarsometatarsal_2": ["tarsometatarsal_2"],
    "metatarsophalangeal_2": ["metatarsophalangeal_2"],
    "tarsal_distal_interphalangeal_2": ["tarsal_distal_interphalangeal_2"],
    "sternoclavicular": ["sternoclavicular"],
    "acromioclavicular": ["acromioclavicular"],
    "shoulder": ["shoulder"],
    "elbow": ["elbow"],
    "radiocarpal": ["radiocarpal"],
    "carpometacarpal_2..5": ["carpometacarpal_%d" % i for i in range(2, 6)],
    "metacarpophalangeal_2..5": ["metacarpophalangeal_%d" % i for i in range(2, 6)],
    "carpal_proximal_interphalangeal_2..5":
        ["carpal_proximal_interphalangeal_%d" % i for i in range(2, 6)],
    "carpal_distal_interphalangeal_2..5":
        ["carpal_distal_interphalangeal_%d" % i for i in range(2, 6)],
    "thumb:": ["carpometacarpal_1", "metacarpophalangeal_1", "carpal_interphalangeal_1"],
    "sacroiliac": ["sacroiliac"],
    "humanoid_root": ["humanoid_root"],
    "eyeball_joint": ["eyeball_joint"],
    "temporomandibular": ["temporomandibular"],
    # Regions: distributed over the spine joints present at each LOA (see region_joints()).
    "trunk:": "REGION_TRUNK",
    "neck+head:": "REGION_NECK",
}

# Joints the ROM data says to keep locked (no sourced range, "keep locked or model-specific").
LOCKED_FAMILIES = {"carpometacarpal_2..5"}

# The rom data's own LOA 2 distribution lists (checked against the template's spine joints).
ROM_LOA2_TRUNK = ["vl5", "vl3", "vl1", "vt10", "vt6", "vt1"]
ROM_LOA2_NECK = ["vc4", "vc2", "skullbase"]


def is_trunk(name):
    return name.startswith("vl") or name.startswith("vt")


def is_neck(name):
    return name.startswith("vc") or name == "skullbase"


def load_rom(rom):
    """Per joint name: dict side -> (llimit[3], ulimit[3], family); regions separately."""
    by_name = {}
    regions = {}
    for entry in rom["joints"]:
        family = entry["joint"].split(" ")[0]
        if family not in ROM_FAMILIES:
            raise SystemExit("rom_defaults.json: unknown joint family %r" % entry["joint"])
        target = ROM_FAMILIES[family]
        for side in entry["per_side"]:
            limits = (side["llimit_deg_xyz"], side["ulimit_deg_xyz"])
            if isinstance(target, str):
                regions[target] = limits
                continue
            for base in target:
                name = side["prefix"] + base
                by_name[name] = (limits[0], limits[1], family)
    return by_name, regions


def region_joints(names):
    trunk = [n for n in names if is_trunk(n)]
    neck = [n for n in names if is_neck(n)]
    return trunk, neck


def axis_ranges(llimit, ulimit):
    """Per axis: None (no sourced value) or [min, max]; a one-sided null becomes 0 (the
    anatomical zero: the source only quantifies motion to one side, "return to neutral")."""
    out = []
    for lo, hi in zip(llimit, ulimit):
        if lo is None and hi is None:
            out.append(None)
        else:
            out.append([0.0 if lo is None else float(lo), 0.0 if hi is None else float(hi)])
    return out


def classify(ranges, locked):
    """Joint type, hinge axis and limits (docs/hanim.md, "Limits" has the policy)."""
    given = [i for i, r in enumerate(ranges) if r is not None]
    if locked:
        return "fixed", None, {}, "rom_defaults: no sourced range, data says keep locked"
    if not given:
        return "ball", None, {}, "no sourced range: free (H-Anim 1.x: empty limits = unconstrained)"
    if len(given) == 1:
        i = given[0]
        axis = [0.0, 0.0, 0.0]
        axis[i] = 1.0
        return "hinge", axis, {"angle": ranges[i]}, \
            "rom_defaults: one sourced axis (%s): hinge about it" % AXES[i].upper()
    limits = {}
    for i, r in enumerate(ranges):
        limits[AXES[i]] = r if r is not None else [0.0, 0.0]
    locked_axes = [AXES[i].upper() for i, r in enumerate(ranges) if r is None]
    note = "rom_defaults"
    if locked_axes:
        note += "; axis %s has no sourced motion: locked" % ",".join(locked_axes)
    return "ball", None, limits, note


def template_limits(names, loa, rom_by_name, regions):
    """Joint name -> (type, axis, limits_deg, note) for a LOA template."""
    trunk, neck = region_joints(names)
    if loa == 2:
        if trunk != ROM_LOA2_TRUNK or neck != ROM_LOA2_NECK:
            raise SystemExit("LOA 2 spine joints differ from rom_defaults' distribution lists")
    has_subtalar = any(n.endswith("tarsometatarsal_2") for n in names)
    result = {}
    for name in names:
        if name in trunk or name in neck:
            key, members = ("REGION_TRUNK", trunk) if name in trunk else ("REGION_NECK", neck)
            lo, hi = regions[key]
            n = len(members)
            ranges = [[lo[i] / n, hi[i] / n] for i in range(3)]
            region = "trunk" if key == "REGION_TRUNK" else "neck+head"
            result[name] = ("ball", None, {AXES[i]: ranges[i] for i in range(3)},
                            "rom_defaults %s region total divided equally over %d joints (%s)"
                            % (region, n, ", ".join(members)))
            continue
        if name not in rom_by_name:
            result[name] = ("ball", None, {}, "no range-of-motion data: free")
            continue
        lo, hi, family = rom_by_name[name]
        lo, hi = list(lo), list(hi)
        moved = False
        if name.endswith("talocrural") and has_subtalar:
            # rom_defaults: "LOA1 only: at LOA2+ put inversion/eversion on tarsometatarsal_2".
            lo[2] = hi[2] = None
            moved = True
        t, axis, limits, note = classify(axis_ranges(lo, hi), family in LOCKED_FAMILIES)
        if moved:
            note += "; inversion/eversion on tarsometatarsal_2 at LOA 2+"
        result[name] = (t, axis, limits, note)
    return result


# --- The seed paper's 14 joints --------------------------------------------------------------
# "Forward kinematics for virtual agents", sections 2.1, 4.5 and 5: root, pelvis, hip, knee and
# ankle (figure 15) and the arms (shoulder, elbow; wrists complete the arm chains as the ankles
# complete the leg chains). Every articulation is a ball-and-socket joint.
PAPER14 = ["humanoid_root", "sacroiliac",
           "l_hip", "l_knee", "l_talocrural", "r_hip", "r_knee", "r_talocrural",
           "l_shoulder", "l_elbow", "l_radiocarpal", "r_shoulder", "r_elbow", "r_radiocarpal"]

# Per joint family and axis: (paper total, paper wording, [min, max] for the LEFT side).
# Split rule (docs/hanim.md): "motion / h-opposite" keeps the clinical value (rom_defaults
# primary, AAOS for the horizontal shoulder motions) for the named motion and gives the rest of
# the paper's total to the hyper- ("h-") direction; a pair without "h-" shares the difference
# between the paper's total and the clinical total equally. Signs follow rom_defaults.json.
PAPER_RANGES = {
    "shoulder": {
        # abduction = +Z (left), clinical 180 (NW_AAOS); h-adduction 255-180 = 75
        "z": (255, "abduction / h-adduction", [-75.0, 180.0]),
        # flexion = -X, clinical 180 (NW_AAOS); h-extension 240-180 = 60
        "x": (240, "direct flexion / h-extension", [-180.0, 60.0]),
        # horizontal flexion 135 / horizontal extension 45 (AAOS), about the vertical axis;
        # horizontal flexion brings a left arm forward = -Y
        "y": (180, "extension / horizontal flexion", [-135.0, 45.0]),
    },
    "elbow": {
        # flexion = -X, clinical 150 (NW_AAOS); h-extension 160-150 = 10
        "x": (160, "flexion / h-extension", [-150.0, 10.0]),
    },
    "hip": {
        # flexion = -X, clinical 125 (MERCK); h-extension 150-125 = 25
        "x": (150, "flexion / h-extension", [-125.0, 25.0]),
        # abduction = +Z (left): clinical 45 / 25, +15 each to reach 100
        "z": (100, "abduction / adduction", [-40.0, 60.0]),
        # rotation (external = +Y left): clinical 45 / 45, +45 each to reach 180
        "y": (180, "left rotation / right rotation", [-90.0, 90.0]),
    },
    "knee": {
        # flexion = +X, clinical 130 (MERCK); h-extension 135-130 = 5
        "x": (135, "flexion / h-extension", [-5.0, 130.0]),
    },
}


def mirror_range(axis, rng):
    """Right side from left: Y and Z limits negated and swapped (rom_defaults convention)."""
    if axis == "x":
        return list(rng)
    return [-rng[1], -rng[0]]


def paper14_limits(loa1_limits):
    result = {}
    for name in PAPER14:
        family = name[2:] if name[:2] in ("l_", "r_") else name
        if family in PAPER_RANGES:
            limits = {}
            notes = []
            for axis in AXES:
                if axis in PAPER_RANGES[family]:
                    total, wording, rng = PAPER_RANGES[family][axis]
                    if abs((rng[1] - rng[0]) - total) > 1e-9:
                        raise SystemExit("paper split for %s %s does not sum to %s"
                                         % (family, axis, total))
                    limits[axis] = rng if name.startswith("l_") else mirror_range(axis, rng)
                    notes.append("%s: %s %g deg" % (axis.upper(), wording, total))
                else:
                    limits[axis] = [0.0, 0.0]
            locked = [a.upper() for a in AXES if a not in PAPER_RANGES[family]]
            note = "seed paper 4.5 (" + "; ".join(notes) + ")"
            if locked:
                note += "; axes %s not in the paper: locked" % ",".join(locked)
            result[name] = ("ball", None, limits, note)
        else:
            t, axis, limits, note = loa1_limits[name]
            if t == "hinge":
                # Ball-and-socket as the paper says: the hinge angle goes on its axis.
                i = axis.index(1.0)
                limits = {AXES[k]: (limits["angle"] if k == i else [0.0, 0.0]) for k in range(3)}
            result[name] = ("ball", None, limits,
                            "not in the paper's DOF table: LOA 1 template limits (%s)" % note)
    return result


# --- Names and aliases -----------------------------------------------------------------------


def aliases_for(name, names_by_name):
    info = names_by_name[name]
    out = []
    if info.get("hanim1_name") and info["hanim1_name"] != name:
        out.append(info["hanim1_name"])
    for a in (info.get("x3duom_alias") or "").split(","):
        a = a.strip()
        if a and a != name and a not in out:
            out.append(a)
    return out


# --- Sites -----------------------------------------------------------------------------------


def site_name(raw):
    return raw.split(" ")[0]


def sites_for(sites, loa, joints, full_parent, segment_owner):
    """Sites with loa_min <= loa, attached to the joint of this template that owns (or is the
    nearest present ancestor of the owner of) the site's segment."""
    present = {j["name"] for j in joints}
    out = []
    for s in sites:
        if s["loa_min"] > loa:
            continue
        joint = segment_owner.get(s["segment"]) if s["segment"] else None
        while joint is not None and joint not in present:
            joint = full_parent.get(joint)
        out.append({"name": site_name(s["hanim2_site_name"]),
                    "hanim1_name": s["hanim1_name"],
                    "joint": joint,
                    "position": s["position"]})
    return out


# --- Assembly and output ---------------------------------------------------------------------


def sha256(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def source_block(data_dir, used):
    return {
        "generator": "tools/hanim/make_templates.py",
        "data": "shared/data/hanim (provenance of every value: its SOURCES.md)",
        "inputs": [{"file": "data/hanim/" + f, "sha256": sha256(os.path.join(data_dir, f))}
                   for f in used],
    }


def build_template(tid, display, loa, base_joints, limits, names_by_name, sites, data_dir,
                   used, height, extra_note=None, full_parent=None, segment_owner=None):
    joints = []
    for j in base_joints:
        center, center_source = pick_center(j)
        t, axis, lim, note = limits[j["name"]]
        entry = {
            "name": j["name"],
            "hanim1_name": j["hanim1_name"],
            "aliases": aliases_for(j["name"], names_by_name),
            "parent": j["parent"],
            "center": center,
            "center_source": center_source,
            "segment": j["segment"],
            "type": t,
        }
        if axis is not None:
            entry["axis"] = axis
        entry["limits_deg"] = lim
        entry["limits_source"] = note
        joints.append(entry)
    out = {
        "format": FORMAT,
        "version": FORMAT_VERSION,
        "id": tid,
        "display_name": display,
        "loa": loa,
        "height_m": height,
        "source": source_block(data_dir, used),
    }
    if extra_note:
        out["source"]["note"] = extra_note
    out["joints"] = joints
    out["sites"] = sites_for(sites, 1 if loa is None else loa, joints, full_parent,
                             segment_owner)
    return out


def reduce_to(joints, keep, full_parent):
    """The joints named in `keep`, each hung on its nearest kept ancestor (H-Anim LOA rule)."""
    by_name = {j["name"]: j for j in joints}
    out = []
    for name in keep:
        j = dict(by_name[name])
        p = j["parent"]
        while p is not None and p not in keep:
            p = full_parent[p]
        j["parent"] = p
        out.append(j)
    return out


def dumps(doc):
    """Readable and diff-friendly: one joint / site per line."""
    lines = ["{"]
    keys = list(doc.keys())
    for k in keys:
        v = doc[k]
        comma = "," if k != keys[-1] else ""
        if k in ("joints", "sites"):
            lines.append(' "%s": [' % k)
            for i, item in enumerate(v):
                c = "," if i != len(v) - 1 else ""
                lines.append("  " + json.dumps(item, ensure_ascii=False) + c)
            lines.append(" ]" + comma)
        else:
            lines.append(' "%s": %s%s' % (k, json.dumps(v, ensure_ascii=False), comma))
    lines.append("}")
    return "\n".join(lines) + "\n"


def check_finite(doc):
    def walk(v):
        if isinstance(v, float) and not math.isfinite(v):
            raise SystemExit("non-finite number in output")
        if isinstance(v, dict):
            for x in v.values():
                walk(x)
        if isinstance(v, list):
            for x in v:
                walk(x)
    walk(doc)


def generate(data_dir):
    def load(name):
        with open(os.path.join(data_dir, name), encoding="utf-8") as f:
            return json.load(f)

    loas = {n: load("loa%d.json" % n) for n in (1, 2, 3)}
    names = load("loa4_names.json")
    rom = load("rom_defaults.json")
    sites = load("sites_end_effectors.json")
    names_by_name = {j["name"]: j for j in names}
    full_parent = {j["name"]: j["parent"] for j in names}
    segment_owner = {j["segment"]: j["name"] for j in names}
    rom_by_name, regions = load_rom(rom)

    height = next(s["position"][1] for s in sites if s["hanim2_feature_point"] == "skull_vertex")
    common = ["loa4_names.json", "rom_defaults.json", "sites_end_effectors.json", "SOURCES.md"]

    outputs = {}
    limits_by_loa = {}
    counts = {1: 18, 2: 71, 3: 94}
    for loa in (1, 2, 3):
        joints = loas[loa]
        if len(joints) != counts[loa]:
            raise SystemExit("loa%d.json has %d joints, expected %d" % (loa, len(joints),
                                                                        counts[loa]))
        lim = template_limits([j["name"] for j in joints], loa, rom_by_name, regions)
        limits_by_loa[loa] = lim
        outputs["loa%d" % loa] = build_template(
            "loa%d" % loa, "H-Anim LOA %d (%d joints)" % (loa, counts[loa]), loa, joints, lim,
            names_by_name, sites, data_dir, ["loa%d.json" % loa] + common, height,
            full_parent=full_parent, segment_owner=segment_owner)

    paper_joints = reduce_to(loas[1], PAPER14, {j["name"]: j["parent"] for j in loas[1]})
    outputs["paper14"] = build_template(
        "paper14", "Seed paper (14 joints)", None, paper_joints, paper14_limits(limits_by_loa[1]),
        names_by_name, sites, data_dir, ["loa1.json"] + common, height,
        extra_note="The 14 joints of 'Forward kinematics for virtual agents' (root, pelvis, hips, "
                   "knees, ankles, shoulders, elbows, wrists) as H-Anim LOA 1 joints, every one a "
                   "ball-and-socket joint, with the paper's DOF ranges (section 4.5) split as "
                   "docs/hanim.md explains.",
        full_parent=full_parent, segment_owner=segment_owner)

    outputs["names"] = {
        "format": "marionette-hanim-names",
        "version": FORMAT_VERSION,
        "source": source_block(data_dir, common[:1] + ["SOURCES.md"]),
        "joints": [{"name": j["name"], "parent": j["parent"], "loa": j["loa"],
                    "aliases": aliases_for(j["name"], names_by_name)} for j in names],
    }
    for doc in outputs.values():
        check_finite(doc)
    return outputs


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    repo = os.path.dirname(os.path.dirname(here))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default=os.path.join(repo, "..", "shared", "data", "hanim"),
                        help="folder with the shared H-Anim data (default: ../shared/data/hanim)")
    parser.add_argument("--out", default=os.path.join(repo, "resources", "hanim"),
                        help="output folder (default: resources/hanim)")
    parser.add_argument("--check", action="store_true",
                        help="do not write; fail if the committed files differ")
    args = parser.parse_args()

    missing = [f for f in INPUT_FILES if not os.path.isfile(os.path.join(args.data, f))]
    if missing:
        print("missing input files in %s: %s" % (args.data, ", ".join(missing)), file=sys.stderr)
        return 2
    outputs = generate(args.data)
    status = 0
    for tid, doc in outputs.items():
        path = os.path.join(args.out, tid + ".json")
        text = dumps(doc)
        if args.check:
            try:
                with open(path, encoding="utf-8") as f:
                    same = f.read() == text
            except OSError:
                same = False
            if not same:
                print("out of date: %s" % path, file=sys.stderr)
                status = 1
        else:
            with open(path, "w", encoding="utf-8") as f:
                f.write(text)
            print("wrote %s (%d joints)" % (path, len(doc["joints"])))
    return status


if __name__ == "__main__":
    sys.exit(main())
