"""Which artists move: a picture marks them with ``moves``, and the live demo draws only these on each step."""

import weakref

#: The artists a picture's ``show`` changes, marked by ``moves``. (Weak: an artist of a figure
#: that was cleared or closed drops out by itself.)
MOVING = weakref.WeakSet()


def moves(*artists):
    """Mark the artists a picture's ``show`` updates (with ``set_data``, ``set_text``, ...): the
    live demo draws everything else once, and only these on each step. Returns the first artist,
    so that ``line = moves(ax.plot(...)[0])`` reads as the drawing it is.

    Mark artists of an axes or of the figure itself (a line, a collection, a title, a legend),
    not a part of one (a legend's text): a part is drawn with its whole.
    """
    for artist in artists:
        MOVING.add(artist)
    return artists[0] if artists else None
