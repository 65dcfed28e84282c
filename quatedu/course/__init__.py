"""The course: one module per chapter, holding that chapter's figures, demos and exercise checkers.

Each chapter has one name, its notebook's stem, and one module. The name is the notebook
``notebooks/<name>.ipynb`` and the chapter's presenter page ``demos/<name>.ipynb`` (every
chapter but 0 has one); the module, a Python name, is ``quatedu/course/<module>.py`` and is
tested by ``tests/course/test_<module>.py``. ``CHAPTERS`` below is this table, and
tests/test_layout.py checks the tree against it, both ways:

======  ======================================  =========  ==================================
 ch.    name                                    presenter  module
======  ======================================  =========  ==================================
 0      00-start-here                           —          ``start_here``
 1      01-complex-numbers-and-2d-rotation      yes        ``complex_numbers``
 2      02-hamiltons-algebra                    yes        ``hamiltons_algebra``
 3      03-rotating-vectors                     yes        ``rotating_vectors``
 4      04-the-three-sphere                     yes        ``three_sphere``
 5      05-euler-angles                         yes        ``euler_angles``
 6      06-gimbal-lock                          yes        ``gimbal_lock``
 7      07-conventions-fingerprinted            yes        ``conventions_fingerprinted``
 8      08-exp-log-and-angular-velocity         yes        ``exp_log_and_angular_velocity``
 9      09-interpolation                        yes        ``interpolation``
 10     10-rotations-in-practice                yes        ``rotations_in_practice``
 11     11-camera                               yes        ``quaternion_camera``
 12     12-trackball                            yes        ``mouse_trackball``
 13     13-transforms                           yes        ``eigen_transforms``
 14     14-dual-quaternions                     yes        ``dual_quaternions``
 15     15-numerical-drift                      yes        ``numerical_drift``
======  ======================================  =========  ==================================

A chapter's notebook imports the library (``import quatedu as qe``) and its own module
here, nothing else of the course; its presenter page imports the same module.

What many chapters share lives in four modules the chapters import, never each
other: ``kit`` (the aircraft, the letter F, 3-D axes, animations, presenter mode),
``demo`` (the Demo machinery: a drawing function and its controls), ``exercise``
(the checker machinery) and ``source_tutorial`` (the source tutorial's C++
``Quaternion`` class, transliterated once, as it is printed). The course needs
matplotlib and ipywidgets (``pip install -e '.[course]'``); the library does not.
"""

#: Each chapter's module and its name (its notebook's stem, and its presenter page's), in the
#: order of the course: the table above.
CHAPTERS = {
    "start_here": "00-start-here",
    "complex_numbers": "01-complex-numbers-and-2d-rotation",
    "hamiltons_algebra": "02-hamiltons-algebra",
    "rotating_vectors": "03-rotating-vectors",
    "three_sphere": "04-the-three-sphere",
    "euler_angles": "05-euler-angles",
    "gimbal_lock": "06-gimbal-lock",
    "conventions_fingerprinted": "07-conventions-fingerprinted",
    "exp_log_and_angular_velocity": "08-exp-log-and-angular-velocity",
    "interpolation": "09-interpolation",
    "rotations_in_practice": "10-rotations-in-practice",
    "quaternion_camera": "11-camera",
    "mouse_trackball": "12-trackball",
    "eigen_transforms": "13-transforms",
    "dual_quaternions": "14-dual-quaternions",
    "numerical_drift": "15-numerical-drift",
}
