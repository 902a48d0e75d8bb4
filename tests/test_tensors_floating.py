"""The float mirror exactchiral.floating.tensors against the exact tensors layer."""

import random

import numpy as np
import pytest

from exactchiral.floating import tensors as ft
from exactchiral import tensors as et
from exactchiral.tensors import constraints as ec
from exactchiral.tensors.instances import generic_cameras, images, line_images, world_point


def close_up_to_scale(a, b):
    a, b = np.ravel(a), np.ravel(b)
    a, b = a / np.linalg.norm(a), b / np.linalg.norm(b)
    return min(np.linalg.norm(a - b), np.linalg.norm(a + b)) < 1e-8


@pytest.mark.parametrize("convention", ["hartley-mundy", "triggs"])
def test_float_tensors_match_exact(convention):
    rng = random.Random(3)
    cams = generic_cameras(rng, 4)
    P = [c.to_numpy() for c in cams]
    exact = et.all_matching_tensors(cams, convention)
    fl = ft.all_matching_tensors(P, convention)
    assert set(exact) == set(fl)
    for k, v in exact.items():
        assert np.allclose(fl[k], v.to_numpy(), rtol=1e-9, atol=1e-9), k


def test_float_constraints_and_estimation():
    rng = random.Random(4)
    cams = generic_cameras(rng, 4)
    P = [c.to_numpy() for c in cams]
    X, Y = world_point(rng, cams), world_point(rng, cams)
    us = [u.to_numpy() for u in images(cams, X)]
    ls = [l.to_numpy() for l in line_images(cams, X, Y)]
    F, T, Q = ft.fundamental_matrix(P[0], P[1]), ft.trifocal_tensor(*P[:3]), ft.quadrifocal_tensor(*P)
    scale = np.linalg.norm(us[0]) * np.linalg.norm(us[1]) * np.linalg.norm(F)
    assert abs(ft.epipolar(F, us[0], us[1])) < 1e-10 * scale
    assert np.abs(ft.trilinear_529(T, *us[:3])).max() < 1e-9 * np.abs(T).max() * 1e6
    assert close_up_to_scale(ft.line_transfer(T, ls[1], ls[2]), ls[0])
    assert close_up_to_scale(ft.point_transfer(T, us[0], us[1]), us[2])
    exact_T = et.trifocal_tensor(*cams[:3])
    assert np.allclose(ft.trilinear_529(T, *us[:3]), ec.trilinear_529(exact_T, *images(cams, X)[:3]).to_numpy(),
                       atol=1e-3)
    matches = [images(cams, world_point(rng, cams)) for _ in range(8)]
    mf = [[u.to_numpy() for u in m] for m in matches]
    Fe, _ = ft.estimate_fundamental([m[:2] for m in mf])
    assert close_up_to_scale(Fe, F)
    Te, s = ft.estimate_trifocal([m[:3] for m in mf[:7]])
    assert close_up_to_scale(Te, T)
    e2, e3 = ft.epipoles_from_trifocal(T)
    assert close_up_to_scale(e2, ft.epipole(image=P[1], of=P[0])) and close_up_to_scale(e3, ft.epipole(image=P[2], of=P[0]))
    Qe, s = ft.estimate_quadrifocal([m for m in mf[:6]])
    assert close_up_to_scale(Qe, Q)
    with pytest.raises(ValueError):
        ft.fundamental_matrix(P[0], P[1], "hz")
