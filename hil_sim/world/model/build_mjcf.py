#!/usr/bin/env python3
"""Builds the bench's MuJoCo 2.2.2 model (MJCF) of ANYmal C with sensorized feet.

Inputs: the installed ANYmal C URDF (example-robot-data) for kinematics, masses, inertias and
collision primitives, and hil_sim/world/robot/anymal_sf.yaml for everything the URDF does not
know (the sensorized foot, motors, physics step). Nothing of the third-party robot is committed:
this runs at build time and writes the model into the build tree.

The URDF tree becomes nested MJCF bodies (fixed joints = bodies without joints, then fused into
their parents), the base gets a free joint, each point-foot sphere is replaced by the passive
universal ankle (pitch then roll) carrying the 100 x 60 mm sole, and the model gets IMU and
F/T sites with MuJoCo sensors and one torque motor per drive, named like the drive's joint.
The terrain is not part of this file: the bench replaces the `<!-- SF_TERRAIN -->` marker in
the world body with the scenario's terrain.
"""
import argparse
import math
import pathlib
import sys
import xml.etree.ElementTree as ET

import numpy
import yaml

TERRAIN_MARKER = "SF_TERRAIN"
# Ankle end stops: metal on metal, so much stiffer than MuJoCo's default soft limit (which
# lets a loaded sole on its edge pass the stop by 10 deg and more).
LIMIT_SOLREF = "0.004 1"
LIMIT_SOLIMP = "0.95 0.99 0.001"


def fmt(values):
    return " ".join(f"{v:.9g}" for v in values)


def origin_attrs(elem):
    """pos/euler of a URDF <origin> (rpy = fixed-axis XYZ, matching eulerseq="XYZ")."""
    attrs = {}
    origin = elem.find("origin") if elem is not None else None
    if origin is not None:
        xyz = [float(v) for v in origin.get("xyz", "0 0 0").split()]
        rpy = [float(v) for v in origin.get("rpy", "0 0 0").split()]
        if any(xyz):
            attrs["pos"] = fmt(xyz)
        if any(rpy):
            attrs["euler"] = fmt(rpy)
    return attrs


def box_inertia(mass, sx, sy, sz):
    """Diagonal inertia of a solid box of full sizes sx, sy, sz."""
    return [mass / 12.0 * (sy * sy + sz * sz), mass / 12.0 * (sx * sx + sz * sz),
            mass / 12.0 * (sx * sx + sy * sy)]


class Converter:
    def __init__(self, urdf_root, params):
        self.links = {l.get("name"): l for l in urdf_root.findall("link")}
        self.children = {}
        for j in urdf_root.findall("joint"):
            self.children.setdefault(j.find("parent").get("link"), []).append(j)
        self.params = params
        legs = params["urdf"]["legs"]
        self.foot_links = {f"{leg}_{params['urdf']['foot_frame']}": leg for leg in legs}
        self.point_foot_r = float(params["urdf"]["point_foot_geom_radius_m"])
        self.replaced_point_feet = 0

    def add_inertial(self, body, link):
        inertial = link.find("inertial")
        if inertial is None:
            return
        mass = float(inertial.find("mass").get("value"))
        if mass <= 0.0:
            return  # frame-only links: nothing to add
        i = inertial.find("inertia")
        full = [float(i.get(k, "0")) for k in ("ixx", "iyy", "izz", "ixy", "ixz", "iyz")]
        xx, yy, zz, xy, xz, yz = full
        if min(numpy.linalg.eigvalsh([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])) <= 0.0:
            # ANYmal C's "hatch" has products equal to its moments (not a physical inertia);
            # keep its principal moments, as a 142 g lid's products do not matter here.
            print(f"build_mjcf: link {link.get('name')}: inertia not positive definite, "
                  "using its diagonal", file=sys.stderr)
            full = [xx, yy, zz, 0.0, 0.0, 0.0]
        attrs = dict(pos="0 0 0")  # MJCF requires pos on <inertial>
        attrs.update(origin_attrs(inertial))
        ET.SubElement(body, "inertial", dict(attrs, mass=f"{mass:.9g}", fullinertia=fmt(full)))

    def add_collisions(self, body, link):
        for n, col in enumerate(link.findall("collision")):
            geo = col.find("geometry")
            attrs = dict(origin_attrs(col), name=f"{link.get('name')}_col{n}")
            if geo.find("box") is not None:
                size = [float(v) / 2.0 for v in geo.find("box").get("size").split()]
                attrs.update(type="box", size=fmt(size))
            elif geo.find("cylinder") is not None:
                c = geo.find("cylinder")
                attrs.update(type="cylinder",
                             size=fmt([float(c.get("radius")), float(c.get("length")) / 2.0]))
            elif geo.find("sphere") is not None:
                r = float(geo.find("sphere").get("radius"))
                if link.get("name") in self.foot_links and abs(r - self.point_foot_r) < 1e-9:
                    self.replaced_point_feet += 1
                    continue  # the point foot: replaced by the sensorized foot
                attrs.update(type="sphere", size=fmt([r]))
            else:
                raise SystemExit(f"build_mjcf: link {link.get('name')}: unsupported collision "
                                 "geometry (only box, cylinder, sphere)")
            ET.SubElement(body, "geom", attrs)

    def add_link(self, parent_elem, link_name, joint=None):
        link = self.links[link_name]
        attrs = {"name": link_name}
        if joint is not None:
            attrs.update(origin_attrs(joint))
        body = ET.SubElement(parent_elem, "body", attrs)
        if joint is None:
            ET.SubElement(body, "freejoint", name="base")
        elif joint.get("type") == "revolute":
            lim = joint.find("limit")
            ET.SubElement(body, "joint", {
                "name": joint.get("name"), "type": "hinge",
                "axis": joint.find("axis").get("xyz"), "limited": "true",
                "range": fmt([float(lim.get("lower")), float(lim.get("upper"))])})
        elif joint.get("type") != "fixed":
            raise SystemExit(f"build_mjcf: joint {joint.get('name')}: type "
                             f"{joint.get('type')} not supported")
        self.add_inertial(body, link)
        self.add_collisions(body, link)
        if link_name == self.params["torso_imu"]["link"]:
            # Fusing keeps the site's world pose: the IMU sits where the URDF link is.
            ET.SubElement(body, "site", name="torso_imu", pos="0 0 0", size="0.01")
        if link_name in self.foot_links:
            self.add_sensorized_foot(body, self.foot_links[link_name])
        for child in self.children.get(link_name, []):
            self.add_link(body, child.find("child").get("link"), child)
        return body

    def add_sensorized_foot(self, foot_body, leg):
        """Ankle (pitch about S y, then roll about A x) and sole below the URDF foot frame."""
        f = self.params["foot"]
        sole, ankle = f["sole"], f["ankle"]
        centre = [float(v) for v in f["ankle_center_in_foot_frame_m"]]
        length, width = (float(v) for v in sole["size_m"])
        thick = float(sole["thickness_m"])
        bottom = float(sole["bottom_below_ankle_m"])
        sole_z = -(bottom - thick / 2.0)  # sole box centre below the ankle centre

        # Rigid with the shank: F/T sensor, shank PCB (a static body, fused into the shank).
        part = ET.SubElement(foot_body, "body", name=f"{leg}_foot_shank_part", pos=fmt(centre))
        m = float(f["shank_part_mass_kg"])
        ET.SubElement(part, "inertial", pos="0 0 0.03", mass=f"{m:.9g}",
                      diaginertia=fmt(box_inertia(m, 0.04, 0.04, 0.06)))
        shank_imu = [c + float(v) for c, v in zip(centre, f["imu_shank_in_shank_m"])]
        ET.SubElement(foot_body, "site", name=f"{leg}_shank_imu", pos=fmt(shank_imu),
                      size="0.005")

        deg = math.pi / 180.0
        cross = ET.SubElement(foot_body, "body", name=f"{leg}_ankle", pos=fmt(centre))
        def ankle_joint(body, axis_name, axis):
            """Passive ankle hinge: the rubber tube's spring and damping, end stops at the ROM."""
            ET.SubElement(body, "joint", {
                "name": f"{leg}_ANKLE_{axis_name.upper()}", "type": "hinge", "axis": axis,
                "limited": "true",
                "range": fmt([float(v) * deg for v in ankle[f"{axis_name}_range_deg"]]),
                "stiffness": f"{float(ankle[f'{axis_name}_stiffness_nm_per_rad']):.9g}",
                "damping": f"{float(ankle[f'{axis_name}_damping_nms_per_rad']):.9g}",
                "armature": f"{float(ankle['armature_kgm2']):.9g}", "springref": "0",
                "solreflimit": LIMIT_SOLREF, "solimplimit": LIMIT_SOLIMP})

        ankle_joint(cross, "pitch", "0 1 0")
        m = float(f["cross_mass_kg"])
        ET.SubElement(cross, "inertial", pos="0 0 0", mass=f"{m:.9g}",
                      diaginertia=fmt(box_inertia(m, 0.03, 0.03, 0.03)))
        ET.SubElement(cross, "site", name=f"{leg}_ft", pos="0 0 0", size="0.005")

        sole_body = ET.SubElement(cross, "body", name=f"{leg}_sole", pos="0 0 0")
        ankle_joint(sole_body, "roll", "1 0 0")
        m = float(f["sole_part_mass_kg"])
        ET.SubElement(sole_body, "inertial", pos=fmt([0, 0, sole_z]), mass=f"{m:.9g}",
                      diaginertia=fmt(box_inertia(m, length, width, thick)))
        ET.SubElement(sole_body, "geom", {
            "name": f"{leg}_sole", "type": "box", "class": "sole",
            "pos": fmt([0, 0, sole_z]), "size": fmt([length / 2, width / 2, thick / 2]),
            "friction": fmt([float(sole["friction_default"]), 0.005, 0.0001])})
        ET.SubElement(sole_body, "site", name=f"{leg}_foot_frame", pos="0 0 0", size="0.005")
        ET.SubElement(sole_body, "site", name=f"{leg}_sole_imu",
                      pos=fmt(f["imu_sole_in_foot_m"]), size="0.005")


def frame(elem):
    """(R, p) of an element's pos + euler (fixed-axis XYZ) / quat (w x y z) attributes."""
    p = numpy.array([float(v) for v in elem.get("pos", "0 0 0").split()])
    if elem.get("quat") is not None:
        w, x, y, z = (float(v) for v in elem.get("quat").split())
        r = numpy.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                         [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                         [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])
    else:
        roll, pitch, yaw = (float(v) for v in elem.get("euler", "0 0 0").split())
        cr, sr, cp, sp = math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch)
        cy, sy = math.cos(yaw), math.sin(yaw)
        rx = numpy.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
        ry = numpy.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
        rz = numpy.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
        r = rz @ ry @ rx
    return r, p


def set_frame(elem, r, p):
    elem.attrib.pop("euler", None)
    elem.set("pos", fmt(p))
    # rotation matrix -> quaternion (w x y z), numerically safe branch
    t = numpy.trace(r)
    if t > 0:
        s = math.sqrt(t + 1.0) * 2
        q = [0.25 * s, (r[2, 1] - r[1, 2]) / s, (r[0, 2] - r[2, 0]) / s, (r[1, 0] - r[0, 1]) / s]
    else:
        i = int(numpy.argmax(numpy.diag(r)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = math.sqrt(1.0 + r[i, i] - r[j, j] - r[k, k]) * 2
        q = [0.0] * 4
        q[0] = (r[k, j] - r[j, k]) / s
        q[1 + i] = 0.25 * s
        q[1 + j] = (r[j, i] + r[i, j]) / s
        q[1 + k] = (r[k, i] + r[i, k]) / s
    if abs(q[0] - 1.0) > 1e-12:
        elem.set("quat", fmt(q))
    else:
        elem.attrib.pop("quat", None)


def inertia_matrix(inertial):
    if inertial.get("fullinertia") is not None:
        xx, yy, zz, xy, xz, yz = (float(v) for v in inertial.get("fullinertia").split())
        return numpy.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])
    return numpy.diag([float(v) for v in inertial.get("diaginertia").split()])


def fuse_static_bodies(body):
    """Merges every body without a joint into its parent (as MuJoCo's fusestatic does for
    URDF): fewer bodies make each step cheaper. Geoms and sites keep their world pose; the
    inertials of one body are combined about their common centre of mass."""
    for child in list(body.findall("body")):
        fuse_static_bodies(child)
        if child.find("joint") is not None or child.find("freejoint") is not None:
            continue
        rb, pb = frame(child)
        for elem in list(child):
            r, p = frame(elem)
            set_frame(elem, rb @ r, rb @ p + pb)
            if elem.tag == "inertial":  # keep its tensor in the parent's axes
                i = rb @ r @ inertia_matrix(elem) @ (rb @ r).T
                elem.attrib.pop("quat", None)
                elem.attrib.pop("diaginertia", None)
                elem.set("fullinertia", fmt([i[0, 0], i[1, 1], i[2, 2], i[0, 1], i[0, 2],
                                             i[1, 2]]))
            body.append(elem)
        body.remove(child)
    inertials = body.findall("inertial")
    if len(inertials) > 1:
        masses = [float(e.get("mass")) for e in inertials]
        total = sum(masses)
        coms = [frame(e)[1] for e in inertials]
        com = sum(m * c for m, c in zip(masses, coms)) / total
        tensor = numpy.zeros((3, 3))
        for e, m, c in zip(inertials, masses, coms):
            r = frame(e)[0]
            d = c - com
            tensor += r @ inertia_matrix(e) @ r.T + m * (d @ d * numpy.eye(3) - numpy.outer(d, d))
            body.remove(e)
        body.insert(0, ET.Element("inertial", pos=fmt(com), mass=f"{total:.9g}",
                                  fullinertia=fmt([tensor[0, 0], tensor[1, 1], tensor[2, 2],
                                                   tensor[0, 1], tensor[0, 2], tensor[1, 2]])))


def add_proprioception_numerics(mj, params):
    """The torso IMU and joint encoder parameters as MJCF <numeric> fields, so the bench reads
    them from the one model file (names: torso_imu_gyro_<key>, joint_encoders_<key>)."""
    custom = ET.SubElement(mj, "custom")
    imu = params["torso_imu"]
    for part in ("gyro", "accel"):
        for key, value in imu[part].items():
            ET.SubElement(custom, "numeric", name=f"torso_imu_{part}_{key}",
                          data=f"{float(value):.9g}")
    enc = params["joint_encoders"]
    sources = {"truth": 0.0, "differentiated": 1.0}
    if enc["velocity_source"] not in sources:
        raise SystemExit(f"build_mjcf: joint_encoders.velocity_source must be one of "
                         f"{sorted(sources)}, got {enc['velocity_source']!r}")
    for key, value in enc.items():
        v = sources[value] if key == "velocity_source" else float(value)
        ET.SubElement(custom, "numeric", name=f"joint_encoders_{key}", data=f"{v:.9g}")


def build(urdf_path, params):
    urdf = ET.parse(urdf_path).getroot()
    conv = Converter(urdf, params)
    sim = params["simulation"]
    mj = ET.Element("mujoco", model="anymal_c_sensorized_feet")
    ET.SubElement(mj, "compiler", angle="radian", eulerseq="XYZ",
                  inertiafromgeom="false", discardvisual="true",
                  balanceinertia="true")  # some URDF camera inertias violate A + B >= C
    # Friction (robot parameters, measured on v_planks_pitch under the PD hold and under the
    # standard controller, issue 19): MuJoCo's contacts are soft, so a friction force f comes
    # with a sliding speed of about R f / b (R: the constraint's regulariser, b its damping)
    # however far below the friction limit the force is: a loaded sole creeps. impratio
    # divides the friction rows' R. Measured creep of the PD hold over 8 s: impratio 1
    # slid every foot off within 4 s; 10: 21 mm; 100: 3.4-5.1 mm; 300: 1.2-1.8 mm; 1000:
    # 0.4-0.6 mm (the standard controller's front feet at F_par/F_perp ~0.5 against 0.8: 9 cm
    # at 10, 2 cm at 1000), at no cost per step. noslip_iterations 1 removes it too but costs
    # 36 % of MuJoCo's step. The pyramidal cone (4 edges at mu along the contact frame's
    # tangents) still limits a force along the frame's diagonal to mu / sqrt(2): what slides
    # at 0.55-0.58 under 0.8 on the 30 deg plank is that, not creep. The elliptic cone is
    # the exact Coulomb cone (no sliding below mu in any direction; creep 0.1 mm at impratio
    # 1000) but costs 30 % of MuJoCo's step, so it is not the default (hil_sim/README.md).
    ET.SubElement(mj, "option", timestep=f"{float(sim['timestep_s']):.9g}",
                  integrator=str(sim["integrator"]),
                  gravity=fmt([0, 0, -float(sim["gravity_mps2"])]),
                  cone=str(sim["friction_cone"]), impratio=f"{float(sim['impratio']):.9g}")
    ET.SubElement(mj, "size", nconmax="400", njmax="1200")
    default = ET.SubElement(mj, "default")
    # Robot geoms collide with the terrain only (contype 1 / conaffinity 0 against the
    # terrain's 0 / 1): legs may pass through each other, as ANYmal's self-collision
    # avoidance is not part of the bench.
    ET.SubElement(default, "geom", contype="1", conaffinity="0", condim="3")
    sole_default = ET.SubElement(default, "default", {"class": "sole"})
    ET.SubElement(sole_default, "geom", condim="3")
    terrain_default = ET.SubElement(default, "default", {"class": "terrain"})
    ET.SubElement(terrain_default, "geom", contype="0", conaffinity="1", condim="3")

    world = ET.SubElement(mj, "worldbody")
    world.append(ET.Comment(f" {TERRAIN_MARKER} "))
    roots = set(conv.links) - {j.find("child").get("link") for js in conv.children.values()
                               for j in js}
    if roots != {"base"}:
        raise SystemExit(f"build_mjcf: expected the URDF root link 'base', found {sorted(roots)}")
    base = conv.add_link(world, "base")
    fuse_static_bodies(base)
    legs = params["urdf"]["legs"]
    if conv.replaced_point_feet != len(legs):
        raise SystemExit(f"build_mjcf: replaced {conv.replaced_point_feet} point feet, "
                         f"expected {len(legs)}")

    limit = float(params["actuators"]["torque_limit_nm"])
    act = ET.SubElement(mj, "actuator")
    for leg in legs:
        for joint in params["urdf"]["joints"]:
            name = f"{leg}_{joint}"
            ET.SubElement(act, "motor", name=name, joint=name, gear="1", ctrllimited="true",
                          ctrlrange=fmt([-limit, limit]))
    sensors = ET.SubElement(mj, "sensor")
    if conv.links.get(params["torso_imu"]["link"]) is None:
        raise SystemExit(f"build_mjcf: torso_imu.link {params['torso_imu']['link']} is not a "
                         "URDF link")
    ET.SubElement(sensors, "accelerometer", name="torso_imu_acc", site="torso_imu")
    ET.SubElement(sensors, "gyro", name="torso_imu_gyro", site="torso_imu")
    for leg in legs:
        for imu in ("sole_imu", "shank_imu"):
            ET.SubElement(sensors, "accelerometer", name=f"{leg}_{imu}_acc", site=f"{leg}_{imu}")
            ET.SubElement(sensors, "gyro", name=f"{leg}_{imu}_gyro", site=f"{leg}_{imu}")
        ET.SubElement(sensors, "force", name=f"{leg}_ankle_force", site=f"{leg}_ft")
        ET.SubElement(sensors, "torque", name=f"{leg}_ankle_torque", site=f"{leg}_ft")
    add_proprioception_numerics(mj, params)
    ET.indent(mj)
    return ET.tostring(mj, encoding="unicode")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--urdf", required=True, type=pathlib.Path)
    parser.add_argument("--params", required=True, type=pathlib.Path)
    parser.add_argument("--out", required=True, type=pathlib.Path)
    args = parser.parse_args()
    params = yaml.safe_load(args.params.read_text())
    text = build(args.urdf, params)
    tmp = args.out.with_suffix(".tmp")
    tmp.write_text("<!-- generated by hil_sim/world/model/build_mjcf.py; do not edit -->\n"
                   + text + "\n")
    tmp.replace(args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
