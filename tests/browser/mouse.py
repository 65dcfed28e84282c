"""A mouse drag in the browser, as a learner makes one on the trackball."""


def drag_across(page, locator, steps=10, dx=8, dy=3):
    """Press at the middle of ``locator``, move down and to the right in steps, release."""
    box = locator.bounding_box()
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.move(x, y)
    page.mouse.down()
    for step in range(1, steps + 1):
        page.mouse.move(x + dx * step, y + dy * step)
        page.wait_for_timeout(50)
    page.mouse.up()
