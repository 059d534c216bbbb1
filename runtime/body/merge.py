"""Merging the links a URDF joins by fixed joints into one rigid body each.

A chain of links held rigidly together is one body to the physics: merging them leaves the
dynamics exactly as they were (masses summed, centre of mass and inertia combined by the
parallel-axis theorem) while the simulator has far fewer links to step. PyBullet's own
URDF_MERGE_FIXED_LINKS loses the merged links' centres of mass, so this is done here.
"""
from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np


def sub_element(elem: ET.Element, path: str) -> ET.Element:
    """The element at `path` under `elem`, one the URDF format requires."""
    found = elem.find(path)
    if found is None:
        raise ValueError(f"URDF <{elem.tag} name={elem.get('name')!r}> has no <{path}>")
    return found


def attribute(elem: ET.Element, key: str) -> str:
    """An attribute the URDF format requires."""
    value = elem.get(key)
    if value is None:
        raise ValueError(f"URDF <{elem.tag} name={elem.get('name')!r}> has no {key!r}")
    return value


def _rpy_matrix(rpy) -> np.ndarray:
    r, p, y = rpy
    rx = np.array([[1, 0, 0], [0, np.cos(r), -np.sin(r)], [0, np.sin(r), np.cos(r)]])
    ry = np.array([[np.cos(p), 0, np.sin(p)], [0, 1, 0], [-np.sin(p), 0, np.cos(p)]])
    rz = np.array([[np.cos(y), -np.sin(y), 0], [np.sin(y), np.cos(y), 0], [0, 0, 1]])
    return rz @ ry @ rx


def _matrix_rpy(rot: np.ndarray) -> tuple[float, float, float]:
    pitch = float(np.arcsin(np.clip(-rot[2, 0], -1.0, 1.0)))
    if abs(np.cos(pitch)) > 1e-9:
        return float(np.arctan2(rot[2, 1], rot[2, 2])), pitch, float(np.arctan2(rot[1, 0], rot[0, 0]))
    return float(np.arctan2(-rot[1, 2], rot[1, 1])), pitch, 0.0


def _origin(elem: ET.Element | None) -> tuple[np.ndarray, np.ndarray]:
    """(rotation, translation) of an element's <origin>, identity where absent."""
    origin = None if elem is None else elem.find("origin")
    if origin is None:
        return np.eye(3), np.zeros(3)
    xyz = [float(v) for v in origin.get("xyz", "0 0 0").split()]
    rpy = [float(v) for v in origin.get("rpy", "0 0 0").split()]
    return _rpy_matrix(rpy), np.array(xyz)


def _set_origin(elem: ET.Element, rot: np.ndarray, xyz: np.ndarray) -> None:
    origin = elem.find("origin")
    if origin is None:
        origin = ET.Element("origin")
        elem.insert(0, origin)
    origin.set("xyz", " ".join(repr(float(v)) for v in xyz))
    origin.set("rpy", " ".join(repr(v) for v in _matrix_rpy(rot)))


_INERTIA_KEYS = ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")


def _inertial(link: ET.Element, rot: np.ndarray, xyz: np.ndarray):
    """Mass, centre of mass and inertia tensor (about the centre) in the frame that places
    the link at (rot, xyz)."""
    inertial = link.find("inertial")
    if inertial is None:
        return 0.0, np.zeros(3), np.zeros((3, 3))
    mass = float(attribute(sub_element(inertial, "mass"), "value"))
    r_com, t_com = _origin(inertial)
    values = dict(zip(_INERTIA_KEYS, (0.0,) * 6))
    node = inertial.find("inertia")
    if node is not None:
        values.update({k: float(node.get(k, 0.0)) for k in _INERTIA_KEYS})
    tensor = np.array([[values["ixx"], values["ixy"], values["ixz"]],
                       [values["ixy"], values["iyy"], values["iyz"]],
                       [values["ixz"], values["iyz"], values["izz"]]])
    r = rot @ r_com
    return mass, rot @ t_com + xyz, r @ tensor @ r.T


def _write_inertial(link: ET.Element, parts) -> None:
    mass = sum(m for m, _, _ in parts)
    if mass <= 0.0:
        return
    com = sum(m * c for m, c, _ in parts) / mass
    tensor = np.zeros((3, 3))
    for m, c, inertia in parts:
        d = c - com
        tensor += inertia + m * (d @ d * np.eye(3) - np.outer(d, d))
    old = link.find("inertial")
    if old is not None:
        link.remove(old)
    inertial = ET.SubElement(link, "inertial")
    ET.SubElement(inertial, "mass", value=repr(float(mass)))
    ET.SubElement(inertial, "inertia", {
        k: repr(float(tensor[i, j])) for k, (i, j) in zip(
            _INERTIA_KEYS, ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)))})
    _set_origin(inertial, np.eye(3), com)


def merge_fixed_links(robot: ET.Element) -> None:
    """Fold every link hanging from a fixed joint into its parent, in place."""
    links = {attribute(link, "name"): link for link in robot.findall("link")}
    while True:
        fixed = next((j for j in robot.findall("joint") if j.get("type") == "fixed"), None)
        if fixed is None:
            return
        parent = links[attribute(sub_element(fixed, "parent"), "link")]
        child = links.pop(attribute(sub_element(fixed, "child"), "link"))
        rot, xyz = _origin(fixed)
        _write_inertial(parent, [_inertial(parent, np.eye(3), np.zeros(3)),
                                 _inertial(child, rot, xyz)])
        for tag in ("visual", "collision"):
            for geom in child.findall(tag):
                r, t = _origin(geom)
                _set_origin(geom, rot @ r, rot @ t + xyz)
                parent.append(geom)
        for joint in robot.findall("joint"):
            joint_parent = sub_element(joint, "parent")
            if attribute(joint_parent, "link") == attribute(child, "name"):
                r, t = _origin(joint)
                _set_origin(joint, rot @ r, rot @ t + xyz)
                joint_parent.set("link", attribute(parent, "name"))
        robot.remove(fixed)
        robot.remove(child)
