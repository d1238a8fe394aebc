"""Cramér-Rao bound of the pose fit for a layout at given magnet positions (mm, degrees).

Without --axis the bound is the worst case over magnet axes (sampled on a hemisphere). With a finite
magnet (``[magnet] model = "cylinder"`` or ``"cuboid"``) the bound is the exact model's, and the column
dipole_bias is the error a point-dipole fit would make there on noise-free data (mm): where it exceeds
the bound, the finite model is needed.

With a layout of K magnets, give --at K times (one position per magnet, in the layout's order) and
optionally --axis (default 0,0,1 for all): one row per magnet with its bound in the joint fit and its
inflation (the bound over the bound with the other magnets' poses, and the background if fitted,
known: the fit's own too-close measure; > 4: too close to separate).

--fit-moment and --fit-background bound the fit ``magloc solve`` makes with them, for one magnet and
for K: the background is one per sensor group when the layout names groups (``group_background``),
one uniform field otherwise. The first header line says which.
"""

from __future__ import annotations

import numpy as np

from magloc.errors import InputError
from magloc.localize.fit.crlb import crlb, dipole_bias, joint_bound, load_solvable_layout, worst_case_crlb
from magloc.localize.fit.joint import check_unknowns
from magloc.localize.fit.unknowns import Unknowns
from magloc.validate import floats


def _vec3(text: str, name: str) -> np.ndarray:
    return floats(text, 3, name, "three comma-separated numbers x,y,z")


def _unit_axis(text: str) -> np.ndarray:
    axis = _vec3(text, "--axis")
    if np.linalg.norm(axis) == 0:
        raise InputError(f"Input --axis must be a non-zero vector; instead received {text!r}.")
    return axis / np.linalg.norm(axis)


def _position(layout, text: str) -> np.ndarray:
    """An --at value in m, refused where it coincides with a sensor (the dipole field is singular there)."""
    p = _vec3(text, "--at") * 1e-3
    if np.min(np.linalg.norm(layout.positions - p, axis=1)) < 1e-4:
        raise InputError(f"Input --at must not coincide with a sensor; instead received {text!r}.")
    return p


_BACKGROUND_HELP = (
    "a background is an unknown too, as `solve` fits it: 3 per sensor group when the layout names groups, "
    "one uniform field (3) otherwise"
)


def add_arguments(parser) -> None:
    parser.add_argument("--layout", required=True, help="layout TOML file")
    parser.add_argument(
        "--at",
        required=True,
        action="append",
        metavar="X,Y,Z",
        help="magnet position in mm (repeatable; with K magnets: once per magnet, in the layout's order; "
        "negative values as written: --at -20,0,40)",
    )
    parser.add_argument("--axis", metavar="MX,MY,MZ", help="magnet axis (normalized); default: worst case")
    parser.add_argument("--fit-moment", action="store_true", help="the moment is an unknown too (per magnet)")
    parser.add_argument("--fit-background", action="store_true", help=_BACKGROUND_HELP)


def _options(layout, args) -> tuple[dict, str]:
    """The bound's unknowns (the keywords of :func:`crlb` / :func:`joint_bound`, per sensor group as
    ``magloc solve`` fits them: must match cli/solve.py) and the header's note saying which they are."""
    kw = {"fit_moment": args.fit_moment, "fit_background": args.fit_background, "group_background": True}
    note = "; moment fitted" if args.fit_moment else ""
    if args.fit_background:
        unk = Unknowns.for_layout(layout, args.fit_moment, True, True)
        if unk.groups:
            note += f"; background fitted: one per sensor group ({', '.join(layout.group_names)}), 3 unknowns each"
        else:
            note += "; background fitted: one uniform field (3 unknowns; the layout names no sensor groups)"
    return kw, note


def run(args) -> int:
    layout = load_solvable_layout(args.layout)
    kw, note = _options(layout, args)
    if layout.n_magnets > 1:
        return _run_joint(args, layout, kw, note)
    axis = None if args.axis is None else _unit_axis(args.axis)
    finite = layout.magnet.model != "dipole"
    print(
        "# x,y,z [mm]; axis (given or worst case); position_rms [mm]; sigma_x,sigma_y,sigma_z [mm]; angle_rms [deg]"
        + ("; dipole_bias [mm]: a point-dipole fit's error on the exact field" if finite else "")
        + note
    )
    print("x,y,z,mx,my,mz,position_rms,sigma_x,sigma_y,sigma_z,angle_rms" + (",dipole_bias" if finite else ""))
    for text in args.at:
        p = _position(layout, text)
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


def _run_joint(args, layout, kw: dict, note: str) -> int:
    K = layout.n_magnets
    if len(args.at) != K:
        raise InputError(
            f"Input --at must be given once per magnet of the layout ({K}); instead received {len(args.at)} positions."
        )
    check_unknowns(layout, Unknowns.for_layout(layout, kw["fit_moment"], kw["fit_background"], True))
    pos = np.stack([_position(layout, t) for t in args.at])
    axis = np.array([0.0, 0.0, 1.0]) if args.axis is None else _unit_axis(args.axis)
    pr, ar, inf = joint_bound(layout, pos, np.broadcast_to(axis, pos.shape), **kw)
    print(
        "# joint bound: x,y,z [mm]; position_rms [mm]; angle_rms [deg]; inflation (> 4: too close to separate)" + note
    )
    print("magnet,x,y,z,position_rms,angle_rms,inflation")
    for k, label in enumerate(layout.magnet_labels):
        p = pos[k] * 1e3
        print(f"{label},{p[0]:.3f},{p[1]:.3f},{p[2]:.3f},{pr[k] * 1e3:.5f},{np.degrees(ar[k]):.5f},{inf[k]:.4f}")
    return 0
