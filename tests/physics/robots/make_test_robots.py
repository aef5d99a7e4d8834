#!/usr/bin/python3
"""Writes the synthetic test robots of tests/physics/robots: four quadrupeds that are no AIBO,
each reproducing a case a third-party URDF runs into, and their meshes (OBJ, STL, DAE).

Run from anywhere: /usr/bin/python3 tests/physics/robots/make_test_robots.py
Every file it writes is checked in; rerun it only to change the robots.
"""
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
MESHES = os.path.join(HERE, "packages", "anyleg_meshes", "meshes")


# ---- meshes -------------------------------------------------------------------------------

def capsule(radius, length, segments=48, rings=12):
    """A capsule along -z from z = 0 to z = -length: many vertices, all on its hull."""
    vertices, triangles = [], []
    rows = []
    for half, centre, sign in ((0, -radius, 1), (1, -length + radius, -1)):
        for r in range(rings + 1):
            phi = 0.5 * math.pi * r / rings
            if half == 1:
                phi = 0.5 * math.pi * (rings - r) / rings
            z = centre + sign * radius * math.cos(phi) if half == 0 else centre - radius * math.cos(phi)
            ring_radius = radius * math.sin(phi)
            rows.append((z, ring_radius))
    # rows go from the top pole down to the bottom pole
    index = []
    for z, rr in rows:
        row = []
        count = 1 if rr < 1e-12 else segments
        for s in range(count):
            a = 2 * math.pi * s / segments
            row.append(len(vertices))
            vertices.append((rr * math.cos(a), rr * math.sin(a), z))
        index.append(row)
    for upper, lower in zip(index, index[1:]):
        if len(upper) == 1 and len(lower) == 1:
            continue
        for s in range(segments):
            t = (s + 1) % segments
            if len(upper) == 1:
                triangles.append((upper[0], lower[s], lower[t]))
            elif len(lower) == 1:
                triangles.append((upper[s], lower[0], upper[t]))
            else:
                triangles.append((upper[s], lower[s], lower[t]))
                triangles.append((upper[s], lower[t], upper[t]))
    return vertices, triangles


def rounded_box(half_x, half_y, half_z, exponent=0.3, n_lat=32, n_lon=64):
    """A superellipsoid (a box with rounded edges) centred at the origin."""
    def spow(value, p):
        return math.copysign(abs(value) ** p, value)
    vertices = [(0.0, 0.0, half_z)]
    for i in range(1, n_lat):
        v = -0.5 * math.pi + math.pi * (n_lat - i) / n_lat
        for j in range(n_lon):
            u = -math.pi + 2 * math.pi * j / n_lon
            vertices.append((half_x * spow(math.cos(v), exponent) * spow(math.cos(u), exponent),
                             half_y * spow(math.cos(v), exponent) * spow(math.sin(u), exponent),
                             half_z * spow(math.sin(v), exponent)))
    vertices.append((0.0, 0.0, -half_z))
    triangles = []
    bottom = len(vertices) - 1
    for j in range(n_lon):
        k = (j + 1) % n_lon
        triangles.append((0, 1 + j, 1 + k))
    for i in range(n_lat - 2):
        for j in range(n_lon):
            k = (j + 1) % n_lon
            a, b = 1 + i * n_lon + j, 1 + i * n_lon + k
            c, d = 1 + (i + 1) * n_lon + j, 1 + (i + 1) * n_lon + k
            triangles += [(a, c, d), (a, d, b)]
    last = 1 + (n_lat - 2) * n_lon
    for j in range(n_lon):
        k = (j + 1) % n_lon
        triangles.append((last + j, bottom, last + k))
    return vertices, triangles


def write_obj(path, mesh):
    vertices, triangles = mesh
    with open(path, "w") as out:
        out.write("# written by make_test_robots.py\n")
        for v in vertices:
            out.write("v %.6f %.6f %.6f\n" % v)
        for t in triangles:
            out.write("f %d %d %d\n" % (t[0] + 1, t[1] + 1, t[2] + 1))


def write_stl(path, mesh):
    """Binary STL (normals left zero; loaders recompute them)."""
    vertices, triangles = mesh
    with open(path, "wb") as out:
        out.write(b"binary STL written by make_test_robots.py".ljust(80, b" "))
        out.write(struct.pack("<I", len(triangles)))
        for t in triangles:
            out.write(struct.pack("<3f", 0.0, 0.0, 0.0))
            for i in t:
                out.write(struct.pack("<3f", *vertices[i]))
            out.write(struct.pack("<H", 0))


def write_dae(path, mesh):
    """COLLADA 1.4 in millimetres (unit meter="0.001"), Z up: the loader must scale it."""
    vertices, triangles = mesh
    floats = " ".join("%.4f" % (1000.0 * c) for v in vertices for c in v)
    indices = " ".join(str(i) for t in triangles for i in t)
    with open(path, "w") as out:
        out.write(f"""<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="millimeter" meter="0.001"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="shank" name="shank">
      <mesh>
        <source id="shank-positions">
          <float_array id="shank-positions-array" count="{3 * len(vertices)}">{floats}</float_array>
          <technique_common>
            <accessor source="#shank-positions-array" count="{len(vertices)}" stride="3">
              <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="shank-vertices"><input semantic="POSITION" source="#shank-positions"/></vertices>
        <triangles count="{len(triangles)}">
          <input semantic="VERTEX" source="#shank-vertices" offset="0"/>
          <p>{indices}</p>
        </triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene">
      <node id="shank-node"><instance_geometry url="#shank"/></node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
""")


# ---- URDF pieces --------------------------------------------------------------------------

def box_inertia(m, x, y, z):
    return (m * (y * y + z * z) / 12, m * (x * x + z * z) / 12, m * (x * x + y * y) / 12)


def cylinder_inertia(m, r, length):
    side = m * (3 * r * r + length * length) / 12
    return (side, side, m * r * r / 2)


def inertial(m, moments, xyz=(0, 0, 0)):
    return (f'    <inertial>\n      <origin xyz="{xyz[0]:g} {xyz[1]:g} {xyz[2]:g}"/>\n'
            f'      <mass value="{m:g}"/>\n'
            f'      <inertia ixx="{moments[0]:.6g}" ixy="0" ixz="0" iyy="{moments[1]:.6g}" iyz="0" '
            f'izz="{moments[2]:.6g}"/>\n    </inertial>\n')


def joint(name, kind, parent, child, xyz, axis=None, limit=None, rpy=(0, 0, 0)):
    text = (f'  <joint name="{name}" type="{kind}">\n    <parent link="{parent}"/>\n'
            f'    <child link="{child}"/>\n'
            f'    <origin xyz="{xyz[0]:g} {xyz[1]:g} {xyz[2]:g}" rpy="{rpy[0]:g} {rpy[1]:g} {rpy[2]:g}"/>\n')
    if axis:
        text += f'    <axis xyz="{axis[0]:g} {axis[1]:g} {axis[2]:g}"/>\n'
    if limit:
        text += (f'    <limit lower="{limit[0]:g}" upper="{limit[1]:g}" effort="{limit[2]:g}" '
                 f'velocity="{limit[3]:g}"/>\n')
    return text + "  </joint>\n"


def quadruped(name, comment, trunk, legs, extra_links="", root_placeholder=None, hip_mass=None,
              thigh_geometry=None, shank_geometry=None, trunk_geometry=None, trunk_visual=""):
    """trunk = (mass, x, y, z); legs = dict of lengths, radii, masses, effort, bend."""
    m, x, y, z = trunk
    L = legs
    out = [f'<?xml version="1.0"?>\n<!-- {comment}\n     Written by make_test_robots.py. -->\n'
           f'<robot name="{name}">\n']
    if root_placeholder:
        out.append(root_placeholder)
        out.append(joint("base_to_trunk", "fixed", "base_link", "trunk", (0, 0, 0)))
    trunk_collision = trunk_geometry or f'<box size="{x:g} {y:g} {z:g}"/>'
    out.append(f'  <link name="trunk">\n{inertial(m, box_inertia(m, x, y, z))}{trunk_visual}'
               f'    <collision><geometry>{trunk_collision}</geometry></collision>\n  </link>\n')
    out.append(extra_links)
    effort, speed = L["effort"], L["velocity"]
    for leg, sx, sy in (("lf", 1, 1), ("rf", 1, -1), ("lh", -1, 1), ("rh", -1, -1)):
        hx, hy = sx * L["hip_x"], sy * L["hip_y"]
        hip_inertial = ("" if hip_mass is None else
                        inertial(hip_mass, box_inertia(hip_mass, 0.05, 0.05, 0.05)))
        out.append(joint(f"{leg}_hip_roll", "revolute", "trunk", f"{leg}_hip", (hx, hy, 0), (1, 0, 0),
                         (-0.8, 0.8, effort, speed)))
        out.append(f'  <link name="{leg}_hip">\n{hip_inertial}  </link>\n')
        out.append(joint(f"{leg}_hip_pitch", "revolute", f"{leg}_hip", f"{leg}_thigh", (0, 0, 0), (0, 1, 0),
                         (-1.6, 1.6, effort, speed), rpy=(0, L["bend"], 0)))
        l1, r1, m1 = L["thigh"], L["thigh_radius"], L["thigh_mass"]
        thigh = thigh_geometry or f'<cylinder radius="{r1:g}" length="{l1:g}"/>'
        thigh_origin = "" if thigh_geometry else f'<origin xyz="0 0 {-l1 / 2:g}"/>'
        out.append(f'  <link name="{leg}_thigh">\n{inertial(m1, cylinder_inertia(m1, r1, l1), (0, 0, -l1 / 2))}'
                   f'    <collision>{thigh_origin}<geometry>{thigh}</geometry></collision>\n  </link>\n')
        out.append(joint(f"{leg}_knee", "revolute", f"{leg}_thigh", f"{leg}_shank", (0, 0, -l1), (0, 1, 0),
                         (-2.6, 0.1, effort, speed), rpy=(0, -2 * L["bend"], 0)))
        l2, r2, m2 = L["shank"], L["shank_radius"], L["shank_mass"]
        shank = shank_geometry or f'<cylinder radius="{r2:g}" length="{l2:g}"/>'
        shank_origin = "" if shank_geometry else f'<origin xyz="0 0 {-l2 / 2:g}"/>'
        out.append(f'  <link name="{leg}_shank">\n{inertial(m2, cylinder_inertia(m2, r2, l2), (0, 0, -l2 / 2))}'
                   f'    <collision>{shank_origin}<geometry>{shank}</geometry></collision>\n  </link>\n')
        out.append(joint(f"{leg}_foot_fixed", "fixed", f"{leg}_shank", f"{leg}_foot", (0, 0, -l2),
                         rpy=(0, L["bend"], 0)))
        rf, mf = L["foot_radius"], L["foot_mass"]
        out.append(f'  <link name="{leg}_foot">\n{inertial(mf, (0.4 * mf * rf * rf,) * 3)}'
                   f'    <collision><geometry><sphere radius="{rf:g}"/></geometry></collision>\n  </link>\n')
    out.append("</robot>\n")
    with open(os.path.join(HERE, name + ".urdf"), "w") as f:
        f.write("".join(out))


MEDIUM = dict(hip_x=0.16, hip_y=0.12, thigh=0.2, thigh_radius=0.025, thigh_mass=0.8, shank=0.2,
              shank_radius=0.02, shank_mass=0.3, foot_radius=0.025, foot_mass=0.05, effort=40,
              velocity=20, bend=0.4)


def main():
    os.makedirs(MESHES, exist_ok=True)
    write_obj(os.path.join(MESHES, "trunk.obj"), rounded_box(0.22, 0.15, 0.07, n_lat=24, n_lon=48))
    write_stl(os.path.join(MESHES, "thigh.stl"), capsule(0.025, 0.2))
    write_dae(os.path.join(MESHES, "shank.dae"), capsule(0.02, 0.2, segments=40, rings=10))

    # 1. placeholder root and a sensor whose own inertia is invalid, both fixed to a valid trunk
    placeholder = ('  <link name="base_link">\n'
                   '    <inertial><mass value="0.001"/>'
                   '<inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="3e-06"/></inertial>\n'
                   '  </link>\n')
    camera = ('  <link name="depth_camera_front_camera">\n'
              '    <inertial><origin xyz="0.02 0 0"/><mass value="0.1"/>'
              '<inertia ixx="8.67e-06" ixy="0" ixz="0" iyy="0.000669" iyz="0" izz="0.00137"/></inertial>\n'
              '    <collision><origin xyz="0.02 0 0"/><geometry><box size="0.03 0.09 0.03"/></geometry>'
              '</collision>\n  </link>\n'
              + joint("camera_mount", "fixed", "trunk", "depth_camera_front_camera", (0.2, 0, 0.03)))
    quadruped("sensor_quadruped",
              "A 12 kg quadruped whose root is a placeholder link (non-positive-definite inertia)\n"
              "     and whose front camera's inertia violates the triangle inequality; both are fixed\n"
              "     to the trunk, so the merged body is valid.",
              (6.0, 0.4, 0.2, 0.1), MEDIUM, extra_links=camera, root_placeholder=placeholder,
              hip_mass=0.4)

    # 2. massless hip links between the roll and pitch joints: placeholders that move
    quadruped("placeholder_quadruped",
              "An 11 kg quadruped whose hip links (between the roll and the pitch joint) have no\n"
              "     mass: rejected, all four at once, unless placeholder inertias are repaired.",
              (6.0, 0.4, 0.2, 0.1), MEDIUM, hip_mass=None)

    # 3. collision meshes through package://, the trunk hull around the thighs' upper ends
    pkg = "package://anyleg_meshes/meshes/"
    visual = (f'    <visual><geometry><mesh filename="{pkg}trunk.obj"/></geometry></visual>\n'
              f'    <visual><geometry><mesh filename="{pkg}trunk_decals.obj"/></geometry></visual>\n')
    quadruped("mesh_quadruped",
              "A 12 kg quadruped with collision meshes found through a package search path: a\n"
              "     rounded-box trunk (OBJ) whose hull encloses the thighs' upper ends, capsule thighs\n"
              "     (STL) and shanks (DAE, in millimetres). One visual mesh does not exist.",
              (6.0, 0.4, 0.2, 0.1), MEDIUM, hip_mass=0.4,
              trunk_geometry=f'<mesh filename="{pkg}trunk.obj"/>', trunk_visual=visual,
              thigh_geometry=f'<mesh filename="{pkg}thigh.stl"/>',
              shank_geometry=f'<mesh filename="{pkg}shank.dae"/>')
    # its twin with primitive shapes, for the speed comparison
    quadruped("primitive_quadruped",
              "The mesh quadruped's twin with boxes and cylinders: 13 bodies, the same masses.",
              (6.0, 0.4, 0.2, 0.1), MEDIUM, hip_mass=0.4)

    # 4. nothing like an AIBO: 63 kg, 0.35 m leg segments, 300 N m joints
    heavy = dict(hip_x=0.3, hip_y=0.15, thigh=0.35, thigh_radius=0.04, thigh_mass=3.0, shank=0.35,
                 shank_radius=0.03, shank_mass=1.0, foot_radius=0.035, foot_mass=0.2, effort=300,
                 velocity=15, bend=0.5)
    quadruped("heavy_quadruped",
              "A 63 kg quadruped with 0.35 m leg segments, knees bent at the reference pose.",
              (40.0, 0.7, 0.3, 0.15), heavy, hip_mass=1.5)


if __name__ == "__main__":
    main()
