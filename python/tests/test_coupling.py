import pytest

import fvk_sce
from conftest import cli_json

STEEL = dict(thickness=5e-4, young=2e11, noise=5e-3)


def test_coupling_matches_cli():
    g = fvk_sce.coupling(**STEEL, density=8e3, damping_rate=5.0)
    doc = cli_json("g", "--thickness", 5e-4, "--young", 2e11, "--noise", 5e-3,
                   "--density", 8e3, "--damping-rate", 5)
    assert g == doc["g"]
    # The paper's steel sheet: g ≈ 0.08 ("g ~ 0.1").
    assert abs(g - 0.0828) < 1e-3
    g = fvk_sce.coupling(**STEEL, friction=20.0, poisson=0.3)
    doc = cli_json("g", "--thickness", 5e-4, "--young", 2e11, "--noise", 5e-3,
                   "--friction", 20, "--poisson", 0.3)
    assert g == doc["g"]
    # alpha = rho h gamma = 8e3 * 5e-4 * 5 = 20.
    assert fvk_sce.coupling(**STEEL, friction=20.0) == pytest.approx(
        fvk_sce.coupling(**STEEL, density=8e3, damping_rate=5.0), rel=1e-15)


@pytest.mark.parametrize("kw,value", [
    ("thickness", -1.0), ("thickness", 0.0), ("young", 0.0), ("noise", -5e-3),
    ("friction", -1.0), ("poisson", 0.7), ("poisson", -1.0),
])
def test_coupling_bad_input(kw, value):
    args = dict(STEEL, friction=20.0)
    args[kw] = value
    with pytest.raises(ValueError, match=rf"^invalid {kw} = "):
        fvk_sce.coupling(**args)


@pytest.mark.parametrize("kw,value", [("density", -8e3), ("damping_rate", 0.0)])
def test_coupling_bad_density_damping(kw, value):
    args = dict(STEEL, density=8e3, damping_rate=5.0)
    args[kw] = value
    with pytest.raises(ValueError, match=rf"^invalid {kw} = "):
        fvk_sce.coupling(**args)


def test_coupling_friction_forms():
    with pytest.raises(ValueError, match=r"^invalid friction = "):
        fvk_sce.coupling(**STEEL)
    with pytest.raises(ValueError, match=r"^invalid friction = "):
        fvk_sce.coupling(**STEEL, friction=20.0, density=8e3, damping_rate=5.0)
    with pytest.raises(ValueError, match=r"^invalid damping_rate = "):
        fvk_sce.coupling(**STEEL, density=8e3)
    with pytest.raises(ValueError, match=r"^invalid density = "):
        fvk_sce.coupling(**STEEL, damping_rate=5.0)
    with pytest.raises(TypeError, match=r"^thickness must be a real number"):
        fvk_sce.coupling(thickness="thin", young=2e11, noise=5e-3, friction=20.0)
