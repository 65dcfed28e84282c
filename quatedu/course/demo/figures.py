"""The figures a chapter draws into: a new one for the live demo, and the axes ``panels`` lays out."""

#: Dots per inch of a live demo's image: readable on a projector, quick to render and send.
DEMO_DPI = 80


def new_figure(dpi=DEMO_DPI):
    """A figure drawn by Agg alone: pyplot never sees it, so no backend displays it by itself."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    figure = Figure(dpi=dpi)
    FigureCanvasAgg(figure)
    return figure


def panels(figure, figsize, *projections, width_ratios=None):
    """A figure and its axes, side by side: one per projection (``None`` for 2-D, ``"3d"``).

    Without a figure, a new pyplot figure of size ``figsize`` (inches). With one, it is
    cleared and its axes made again, so that a drawing into it looks as if drawn afresh.
    (A live demo calls its picture again only when a control that is not moving changed.)
    """
    if figure is None:
        import matplotlib.pyplot as plt

        figure = plt.figure(figsize=figsize)
    else:
        figure.clear()
        figure.subplots_adjust(**_default_spacing())  # (clear() keeps what the last picture adjusted)
        figure.set_size_inches(figsize)
    grid = figure.add_gridspec(1, len(projections), width_ratios=width_ratios)
    for n, projection in enumerate(projections):
        figure.add_subplot(grid[0, n], projection=projection)
    return figure, figure.axes[0] if len(projections) == 1 else list(figure.axes)


def _default_spacing():
    import matplotlib

    return {name: matplotlib.rcParams[f"figure.subplot.{name}"]
            for name in ("left", "right", "bottom", "top", "wspace", "hspace")}
