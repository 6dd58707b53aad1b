import numpy as np
import pytest

import fvk_sce


@pytest.mark.parametrize("field", ["real", "complex"])
def test_zero_d_curve(field):
    z = fvk_sce.zero_d(field, 11)
    assert set(z) == {"a", "b", "phi", "exact", "closure", "excess"}
    assert list(z["phi"]) == [k / 10 for k in range(11)]
    # φ = 0 is the linear limit (excess 0); the closure underestimates the exact moment.
    assert z["excess"][0] == 0.0 and np.all(z["excess"][1:] > 0)
    np.testing.assert_allclose(z["excess"][1:], z["exact"][1:] / z["closure"][1:] - 1, rtol=1e-12)


@pytest.mark.parametrize("kw,value", [("field", "quaternion"), ("points", 1), ("points", -2)])
def test_zero_d_bad_input(kw, value):
    args = dict(field="real", points=5)
    args[kw] = value
    with pytest.raises(ValueError, match=rf"^invalid {kw} = "):
        fvk_sce.zero_d(**args)
