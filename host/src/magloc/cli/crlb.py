"""Cramér-Rao bound of the pose fit for a layout at given magnet positions (mm, degrees).

Without --axis the bound is the worst case over magnet axes (sampled on a hemisphere). With a finite
magnet (``[magnet] model = "cylinder"`` or ``"cuboid"``) the bound is the exact model's, and the column
dipole_bias is the error a point-dipole fit would make there on noise-free data (mm): where it exceeds
the bound, the finite model is needed.

With a layout of K magnets, give --at K times (one position per magnet, in the layout's order) and
optionally --axis (default 0,0,1 for all): one row per magnet with its bound in the joint fit and its
inflation (the bound over the bound with the other magnets' poses known; > 4: too close to separate).
"""

from __future__ import annotations

import numpy as np

from magloc.checks import floats
from magloc.errors import InputError
from magloc.layout import load_layout
from magloc.localize.crlb import crlb, dipole_bias, joint_bound, worst_case_crlb


def _vec3(text: str, name: str) -> np.ndarray:
    return floats(text, 3, name, "three comma-separated numbers x,y,z")


def add_arguments(parser) -> None:
    parser.add_argument("--layout", required=True, help="layout TOML file")
    parser.add_argument(
        "--at", required=True, action="append", metavar="X,Y,Z", help="magnet position in mm (repeatable)"
    )
    parser.add_argument("--axis", metavar="MX,MY,MZ", help="magnet axis (normalized); default: worst case")
    parser.add_argument("--fit-moment", action="store_true", help="the moment is an unknown too")
    parser.add_argument("--fit-background", action="store_true", help="a uniform background is an unknown too")


def run(args) -> int:
    layout = load_layout(args.layout)
    if layout.n_magnets > 1:
        return _run_joint(args, layout)
    kw = {"fit_moment": args.fit_moment, "fit_background": args.fit_background}
    axis = None
    if args.axis is not None:
        axis = _vec3(args.axis, "--axis")
        if np.linalg.norm(axis) == 0:
            raise InputError(f"Input --axis must be a non-zero vector; instead received {args.axis!r}.")
        axis = axis / np.linalg.norm(axis)
    finite = layout.magnet.model != "dipole"
    print(
        "# x,y,z [mm]; axis (given or worst case); position_rms [mm]; sigma_x,sigma_y,sigma_z [mm]; angle_rms [deg]"
        + ("; dipole_bias [mm]: a point-dipole fit's error on the exact field" if finite else "")
    )
    print("x,y,z,mx,my,mz,position_rms,sigma_x,sigma_y,sigma_z,angle_rms" + (",dipole_bias" if finite else ""))
    for text in args.at:
        p = _vec3(text, "--at") * 1e-3
        if np.min(np.linalg.norm(layout.positions - p, axis=1)) < 1e-4:
            raise InputError(f"Input --at must not coincide with a sensor; instead received {text!r}.")
        if axis is None:
            _, ang, ax = worst_case_crlb(layout, p, **kw)
            b = crlb(layout, p, ax, **kw)
            ang_deg = np.degrees(ang)
        else:
            ax = axis
            b = crlb(layout, p, ax, **kw)
            ang_deg = np.degrees(b.angle_rms)
        s = b.position_std * 1e3
        print(
            f"{p[0] * 1e3:.3f},{p[1] * 1e3:.3f},{p[2] * 1e3:.3f},{ax[0]:.5f},{ax[1]:.5f},{ax[2]:.5f},"
            f"{float(b.position_rms) * 1e3:.5f},{s[0]:.5f},{s[1]:.5f},{s[2]:.5f},{float(ang_deg):.5f}"
            + (f",{float(dipole_bias(layout, p, ax)) * 1e3:.5f}" if finite else "")
        )
    return 0


def _run_joint(args, layout) -> int:
    K = layout.n_magnets
    if len(args.at) != K or args.fit_moment or args.fit_background:
        raise InputError(
            f"Input --at must be given once per magnet of the layout ({K}), without --fit-moment/--fit-background; "
            f"instead received {len(args.at)} positions."
        )
    pos = np.stack([_vec3(t, "--at") for t in args.at]) * 1e-3
    axis = np.array([0.0, 0.0, 1.0]) if args.axis is None else _vec3(args.axis, "--axis")
    if np.linalg.norm(axis) == 0:
        raise InputError(f"Input --axis must be a non-zero vector; instead received {args.axis!r}.")
    pr, ar, inf = joint_bound(layout, pos, np.broadcast_to(axis / np.linalg.norm(axis), pos.shape))
    print("# joint bound: x,y,z [mm]; position_rms [mm]; angle_rms [deg]; inflation (> 4: too close to separate)")
    print("magnet,x,y,z,position_rms,angle_rms,inflation")
    for k, label in enumerate(layout.magnet_labels):
        p = pos[k] * 1e3
        print(f"{label},{p[0]:.3f},{p[1]:.3f},{p[2]:.3f},{pr[k] * 1e3:.5f},{np.degrees(ar[k]):.5f},{inf[k]:.4f}")
    return 0
