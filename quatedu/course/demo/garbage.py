"""Keep the garbage collector's full collections short while a demo is dragged."""

import gc


def keep_full_collections_short():
    """Move every object the kernel holds now into the garbage collector's permanent generation.

    A chapter's kernel holds a great many objects (sympy's expressions and caches, the
    chapter's figures, its data), and CPython's full collection walks every one of them.
    Each step of a demo leaves a few objects that outlive the young collections, so every
    twenty or so steps a full one comes due in the middle of a step and delays its picture
    by as long as that walk takes. Frozen (``gc.freeze``), the objects held now are left out
    of every later collection, which walks only what was made since. They are still freed
    when their last reference goes; only garbage in a reference cycle among them would stay,
    so what is garbage now is collected first. A live demo calls this once it is built.
    (The test suite undoes it after each test, ``gc.unfreeze``: tests/conftest.py.)
    """
    gc.collect()
    gc.freeze()
