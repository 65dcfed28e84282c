"""The laws every chapter's course module keeps (tests/course_laws.py), run once over every chapter
of ``quatedu.course.CHAPTERS``: each checker case its test file lists in ``CASES``
(tests/course/test_<module>.py), and each of its ``DEMOS``. A test's id names the module and the
checker or demo: ``test_demo_draws_at_defaults_and_extremes[gimbal_lock-ring]``."""

import importlib

import pytest
from course_laws import (
    assert_checker_laws,
    assert_demo_blits_like_a_whole_draw,
    assert_demo_draws,
    assert_demo_redraws_in_place,
    assert_demo_widget,
    assert_show_moves_only_what_it_marks,
    case_id,
)

from quatedu.course import CHAPTERS


def _cases():
    for module in CHAPTERS:
        for case in importlib.import_module(f"test_{module}").CASES:  # the chapter's own test file
            yield pytest.param(case, id=f"{module}-{case_id(case)}")


def _demos():
    for module in CHAPTERS:
        demos = importlib.import_module(f"quatedu.course.{module}").DEMOS
        for name in sorted(demos):
            yield pytest.param(module, name, id=f"{module}-{name}")


CASES = list(_cases())
DEMOS = list(_demos())


def demo(module, name):
    return importlib.import_module(f"quatedu.course.{module}").DEMOS[name]


@pytest.mark.parametrize("case", CASES)
def test_checker_accepts_the_right_answer_and_names_the_mistake(case, capsys):
    assert_checker_laws(case, capsys)


@pytest.mark.parametrize(("module", "name"), DEMOS)
def test_demo_draws_at_defaults_and_extremes(module, name):
    assert_demo_draws(demo(module, name))


# the two pixel comparisons take 1-3 s each on this machine: make test runs them, make check not
@pytest.mark.slow
@pytest.mark.parametrize(("module", "name"), DEMOS)
def test_demo_redraws_into_its_figure_as_if_afresh(module, name):
    assert_demo_redraws_in_place(demo(module, name))


@pytest.mark.slow
@pytest.mark.parametrize(("module", "name"), DEMOS)
def test_demo_redraws_only_what_moved_and_looks_the_same(module, name):
    assert_show_moves_only_what_it_marks(demo(module, name))  # the one demo model, kept
    assert_demo_blits_like_a_whole_draw(demo(module, name))


@pytest.mark.parametrize(("module", "name"), DEMOS)
def test_demo_builds_a_widget_with_its_controls(module, name):
    assert_demo_widget(demo(module, name))
