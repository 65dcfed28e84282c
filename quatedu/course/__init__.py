"""The course: one module per chapter, holding that chapter's figures, demos and exercise checkers.

A chapter's notebook imports the library (``import quatedu as qe``) and its own module
here, nothing else of the course:

======  ==================================================  ================================
 ch.    notebook                                            module
======  ==================================================  ================================
 0      00-start-here                                      ``start_here``
 1      01-complex-numbers-and-2d-rotation                 ``complex_numbers``
 2      02-hamiltons-algebra                               ``hamiltons_algebra``
 3      03-rotating-vectors                                ``rotating_vectors``
 4      04-the-three-sphere                                ``three_sphere``
 5      05-euler-angles                                    ``euler_angles``
 6      06-gimbal-lock                                     ``gimbal_lock``
 7      07-conventions-fingerprinted                       ``conventions_fingerprinted``
 8      08-exp-log-and-angular-velocity                    ``exp_log_and_angular_velocity``
 9      09-interpolation                                   ``interpolation``
 10     10-rotations-in-practice                           ``rotations_in_practice``
 11     11-camera                                          ``quaternion_camera``
 12     12-trackball                                       ``mouse_trackball``
 13     13-transforms                                      ``eigen_transforms``
 14     14-dual-quaternions                                ``dual_quaternions``
 15     15-numerical-drift                                 ``numerical_drift``
======  ==================================================  ================================

What many chapters share lives in four modules the chapters import, never each
other: ``kit`` (the aircraft, the letter F, 3-D axes, animations, presenter mode),
``demo`` (the Demo machinery: a drawing function and its controls), ``exercise``
(the checker machinery) and ``source_tutorial`` (the source tutorial's C++
``Quaternion`` class, transliterated once, as it is printed). The course needs
matplotlib and ipywidgets (``pip install -e '.[course]'``); the library does not.
"""

#: Each chapter's module and its notebook (in notebooks/), in the order of the course.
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
