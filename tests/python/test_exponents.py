"""floquet.exponents and floquet.PeriodicMatrix against exact exponents and the CLI."""
import json
import math
import subprocess

import numpy as np
import pytest

import floquet


def sorted_exponents(result):
    return np.sort_complex(result.exponents)


def test_three_forms_of_a_rotated_lti_system_give_its_exponents(rotated):
    constant, terms = rotated.harmonic_terms()
    forms = {
        "harmonic": floquet.PeriodicMatrix.harmonic(constant, terms, period=rotated.period),
        "samples": floquet.PeriodicMatrix.samples(rotated.samples(8), period=rotated.period),
        "from_callable": floquet.PeriodicMatrix.from_callable(rotated, 2, rotated.period),
    }
    for name, matrix in forms.items():
        result = floquet.exponents(matrix, tol=1e-11)
        assert result.converged, name
        assert np.max(np.abs(sorted_exponents(result) - rotated.exact)) < 1e-9, name


def test_result_fields_are_numpy_and_consistent(rotated):
    matrix = floquet.PeriodicMatrix.from_callable(rotated, 2, rotated.period)
    result = floquet.exponents(matrix, tol=1e-10, method="magnus4")
    assert isinstance(result.exponents, np.ndarray) and result.exponents.dtype == np.complex128
    assert result.exponents.shape == (2,) and result.multipliers.shape == (2,)
    assert np.allclose(result.multipliers, np.exp(result.exponents * rotated.period), rtol=1e-12)
    assert result.method == "magnus4"
    assert result.steps > 0 and 0 <= result.error_estimate <= 1e-10
    assert result.status == "converged" and result.warnings == []
    assert result.stability == "stable" and result.verdicts == ["stable", "stable"]
    # Liouville: the sum of the exponents is the mean trace, trace(A_lti) here.
    assert result.sum_exponents == pytest.approx(np.trace(rotated.a_lti), abs=1e-9)


def test_mathieu_matches_the_cli_json(examples, cli):
    model = examples / "mathieu-unstable.yaml"
    printed = subprocess.run([cli, "exponents", str(model), "--json"], check=True,
                             capture_output=True, text=True).stdout
    expected = np.array([complex(*z) for z in json.loads(printed)["exponents"]])
    from_file = floquet.exponents(str(model))
    assert np.max(np.abs(from_file.exponents - expected)) == 0.0  # same code, same bits
    # x'' + (1 - 0.4 cos 2t) x = 0 written here: period pi, 2t is the first harmonic.
    mathieu = floquet.PeriodicMatrix.harmonic(
        [[0.0, 1.0], [-1.0, 0.0]], [(1, [[0.0, 0.0], [0.4, 0.0]], [[0.0, 0.0], [0.0, 0.0]])],
        period=math.pi)
    assert np.max(np.abs(floquet.exponents(mathieu).exponents - expected)) < 1e-9


def test_not_converged_is_a_status_with_a_warning(rotated):
    matrix = floquet.PeriodicMatrix.from_callable(rotated, 2, rotated.period)
    result = floquet.exponents(matrix, tol=1e-15, max_steps=8)
    assert not result.converged and result.status == "not converged"
    assert result.warnings


def test_input_errors_are_value_errors_with_the_cli_message(test_data, cli):
    bad = sorted((test_data / "bad_models").glob("*.yaml"))[0]
    printed = subprocess.run([cli, "exponents", str(bad)], capture_output=True, text=True)
    assert printed.returncode == 2
    with pytest.raises(floquet.InputError) as error:
        floquet.exponents(str(bad))
    assert isinstance(error.value, ValueError)
    assert printed.stderr.strip() == "floquet: error: " + str(error.value)


def test_bad_arguments_are_input_errors(rotated):
    matrix = floquet.PeriodicMatrix.from_callable(rotated, 2, rotated.period)
    with pytest.raises(floquet.InputError, match="rk45"):
        floquet.exponents(matrix, method="rk45")
    with pytest.raises(floquet.InputError, match="tolerance"):
        floquet.exponents(matrix, tol=-1.0)
    with pytest.raises(floquet.InputError, match="path_or_matrix"):
        floquet.exponents(42)
    with pytest.raises(floquet.InputError, match="period"):
        floquet.PeriodicMatrix.harmonic([[1.0]], period=-1.0)


def test_callable_errors(rotated):
    # from_callable evaluates f at once (for the mean), so the errors come from there.
    with pytest.raises(floquet.InputError, match="3x3"):
        floquet.PeriodicMatrix.from_callable(lambda t: np.zeros((2, 2)), 3, 1.0)
    with pytest.raises(floquet.NumericalError) as error:
        floquet.PeriodicMatrix.from_callable(lambda t: np.full((2, 2), np.nan), 2, 1.0)
    assert isinstance(error.value, RuntimeError)

    def raises(t):
        raise ZeroDivisionError("from the user's function")

    with pytest.raises(ZeroDivisionError, match="user's function"):
        floquet.PeriodicMatrix.from_callable(raises, 2, 1.0)


def test_periodic_matrix_evaluates_like_its_definition(rotated):
    constant, terms = rotated.harmonic_terms()
    matrix = floquet.PeriodicMatrix.harmonic(constant, terms, period=rotated.period)
    for t in (0.0, 0.3, 2.0, 7.5):
        assert np.allclose(matrix(t), rotated(t), atol=1e-13)
    assert matrix.shape == (2, 2) and matrix.form == "harmonic"
    assert matrix.period == pytest.approx(rotated.period)
    assert np.allclose(matrix.mean(), constant)
