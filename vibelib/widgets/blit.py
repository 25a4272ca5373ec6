"""Redraw only what a slider moved: blitting for :class:`~vibelib.widgets.base.LiveFigure`.

A full render of a two-panel figure costs 50-80 ms here, most of it text (tick labels, legends);
a slider usually moves a few lines and a title. :class:`Blitter` keeps the rendered figure
*without* the moving artists (the background), and on a move restores it and draws only them:
a few milliseconds. It finds the moving artists itself, from matplotlib's ``stale`` flags:

1. The first full draw is ordinary.
2. When a later move leaves the figure stale, every child of an Axes that changed is marked
   animated (matplotlib then leaves it out of full draws, and its changes no longer make the
   figure stale), and the figure is drawn in full once more.
3. From then on, a move that changes only animated artists leaves ``figure.stale`` False:
   the background is restored and the animated artists drawn on it (``canvas.blit``). A move
   that changes anything else (axis limits, a static artist) is a full draw, as before.

The picture is the one a full draw gives, pixel for pixel: within each Axes the animated
artists are always the *last* ones it draws (everything after the first moving artist in the
Axes' zorder order is animated too, e.g. a legend drawn over a moving line), so drawing them
over the background draws every artist in matplotlib's own order. Axes holding images or
inset Axes above a moving artist are never blitted (always a full draw). Saved figures are
unaffected: matplotlib draws animated artists when saving.

With ipympl (``%matplotlib widget``, Voila) the page asks for each image, one at a time: the
canvas's ``handle_draw`` is pointed at :meth:`Blitter.draw`, so the browser still receives one
image per request, now rendered in a few milliseconds.
"""

import numpy as np
import matplotlib.axis as maxis
import matplotlib.image as mimage
import matplotlib.offsetbox as moffsetbox
import matplotlib.spines as mspines
import matplotlib.text as mtext
from matplotlib.axes import Axes
from matplotlib.transforms import Bbox

__all__ = ["Blitter", "drawn_children"]


def drawn_children(ax):
    """The artists ``ax.draw`` draws after its background patch, in its order.

    As ``matplotlib.axes.Axes.draw`` chooses them: every child but the patch (no spines without
    a frame, no Axis objects with the axis off), sorted by zorder with a stable sort.
    """
    children = [c for c in ax.get_children() if c is not ax.patch]
    if not (ax.axison and ax.get_frame_on()):
        children = [c for c in children if not isinstance(c, mspines.Spine)]
    if not ax.axison:
        children = [c for c in children if not isinstance(c, maxis.Axis)]
    return sorted(children, key=lambda a: a.get_zorder())


def _draws_nothing(artist):
    return not artist.get_visible() or (isinstance(artist, mtext.Text) and not artist.get_text())


def _learnable(artist):
    """Artists whose change is a slider's doing (not an Axis or frame following new limits).

    Empty and hidden ones count: ``set_title`` touches all three titles of an Axes.
    """
    return not isinstance(artist, (maxis.Axis, mspines.Spine, Axes))


def _changed(artist):
    """Whether ``artist`` or a visible part of it (a legend's handle or text) changed.

    Layout boxes (offsetbox) re-place themselves on every draw, and parts that draw nothing
    (an empty legend title) are never drawn, so their flags say nothing about a change.
    """
    return artist.stale or any(_part_changed(c) for c in artist.get_children())


def _part_changed(part):
    if _draws_nothing(part):
        return False
    if not isinstance(part, moffsetbox.OffsetBox) and part.stale:
        return True
    return any(_part_changed(c) for c in part.get_children())


def _blocks_blitting(artist):
    """Drawn even when animated (images) or not drawable alone (inset Axes)."""
    return isinstance(artist, (Axes, mimage.AxesImage))


_PAD = 3        # px around a region: antialiasing and rounding at its edges


def _reach(artist, ax, renderer, moving=True):
    """Where ``artist`` may paint on later moves too (display Bbox, or None for anywhere).

    Clipped artists stay in their clip box (an Axes' lines: its frame); a title changes its text,
    not its line, so it stays in its row; another artist that moves might go anywhere, and one
    animated only because it is drawn over a moving one (a frame, a legend) stays where it is.
    """
    clipbox = artist.get_clip_box() if artist.get_clip_on() else None
    if clipbox is not None:
        return Bbox(clipbox.get_points()).padded(_PAD)
    titles = (ax.title, getattr(ax, "_left_title", None), getattr(ax, "_right_title", None))
    if any(artist is t for t in titles):
        # its row: from below the baseline to two lines above it, whatever the text
        fig = artist.get_figure(root=True)
        y = artist.get_transform().transform(artist.get_position())[1]
        size = artist.get_fontsize() * fig.dpi / 72.0
        return Bbox([[fig.bbox.x0, y - 0.5 * size - _PAD], [fig.bbox.x1, y + 2.0 * size + _PAD]])
    if not moving:
        try:
            box = artist.get_window_extent(renderer)
        except Exception:           # an artist that cannot say: anywhere
            return None
        if _known(box):
            return box.padded(_PAD)
    return None


def _known(box):
    """A real extent: finite, and not a point (a frame's side is a line, zero wide)."""
    return bool(np.isfinite(box.bounds).all() and (box.width > 0 or box.height > 0))


def _overlaps(artist, regions, renderer):
    """Whether ``artist`` (its drawn extent now) meets any of ``regions``; True when unknown."""
    if _draws_nothing(artist):
        return False
    if any(r is None for r in regions):
        return True
    try:
        box = artist.get_window_extent(renderer)
    except Exception:           # an artist that cannot say: assume the worst
        return True
    if not _known(box):
        return True
    return any(box.overlaps(r) for r in regions)


class Blitter:
    """Keep a figure's canvas up to date, drawing only its moving artists when it can.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        Its canvas must be an Agg canvas (Agg, ipympl, inline): one with ``copy_from_bbox``.

    Attributes
    ----------
    blits, full_draws : int
        How many of each :meth:`draw` has done (tests and benchmarks read them).
    animated : list of Artist
        The artists this blitter has marked animated.
    """

    def __init__(self, fig):
        canvas = fig.canvas
        if not (hasattr(canvas, "copy_from_bbox") and hasattr(canvas, "restore_region")):
            raise ValueError(f"fig: blitting needs an Agg canvas, got {type(canvas).__name__}")
        self.fig = fig
        self.background = None
        self._size = None
        self.blits = 0
        self.full_draws = 0
        self.animated = []
        self._parts = {}                # artist -> its parts, animated so changes stay quiet
        self._blocked = set()           # Axes drawn in full whatever moves
        self._cid = fig.canvas.mpl_connect("draw_event", self._on_draw)

    # -- state -------------------------------------------------------------------------------
    def _renderer(self):
        return getattr(self.fig.canvas, "renderer", None)

    def can_blit(self):
        """True when only animated artists changed since the background was kept."""
        renderer = self._renderer()
        return (self.background is not None and not self.fig.stale and renderer is not None
                and self._size == (renderer.width, renderer.height))

    def invalidate(self):
        """Forget the background: the next :meth:`draw` is a full draw."""
        self.background = None

    # -- drawing -----------------------------------------------------------------------------
    def draw(self, *_event):
        """Bring the canvas up to date: a blit when it can, else a full draw.

        Accepts (and ignores) an event argument, so it can stand in for ipympl's
        ``handle_draw``.
        """
        canvas = self.fig.canvas
        if self.can_blit():
            canvas.restore_region(self.background)
            self._draw_animated()
            self.blits += 1
            canvas.blit(self.fig.bbox)       # ipympl: send the changed pixels to the page
            return
        if self.background is not None:      # not the first draw: learn what moved
            self._learn()
        self.full_draws += 1
        canvas.draw()                        # _on_draw keeps the background, draws the rest

    def _on_draw(self, event):
        """After every real full draw: keep the background, then draw the animated artists."""
        renderer = event.renderer
        if (event.canvas is not self.fig.canvas or renderer is not self._renderer()
                or event.canvas.is_saving()
                or "open_group" in vars(renderer)):    # a layout pass (drawing disabled)
            return
        self.background = event.canvas.copy_from_bbox(self.fig.bbox)
        self._size = (renderer.width, renderer.height)
        self._draw_animated()

    def _draw_animated(self):
        drawn = []
        for ax in sorted(self.fig.axes, key=lambda a: a.get_zorder()):
            if not ax.get_visible() or ax in self._blocked:
                continue
            for artist in drawn_children(ax):
                if artist.get_animated():
                    ax.draw_artist(artist)
                    drawn.append(ax)
        # Drawing a legend re-places its boxes, which marks the Axes (and so the figure)
        # stale although nothing changed: that is drawing, not a slider's change.
        for ax in drawn:
            ax.stale = False
        self.fig.stale = False

    def _learn(self):
        """Mark animated the children that changed in stale Axes, and what must draw over them."""
        renderer = self.fig.canvas.get_renderer()
        for ax in self.fig.axes:
            if ax in self._blocked or not ax.stale:
                continue
            drawn = drawn_children(ax)
            moved = [a for a in drawn if not a.get_animated() and _learnable(a) and _changed(a)]
            if not moved:
                continue
            for artist in moved:
                self._animate(artist)
            # An artist drawn after a moving one, on pixels it may paint, must be drawn after
            # it on every move too; one that overlaps none of them can stay in the background.
            reach = []
            for artist in drawn:
                if artist.get_animated():
                    reach.append(_reach(artist, ax, renderer, moving=artist in moved
                                        or artist not in self.animated))
                elif reach and _overlaps(artist, reach, renderer):
                    if _blocks_blitting(artist):
                        self._block(ax, drawn)
                        break
                    self._animate(artist)
                    reach.append(_reach(artist, ax, renderer, moving=False))

    def _block(self, ax, drawn):
        self._blocked.add(ax)
        for artist in drawn:
            if artist in self.animated:
                self._unanimate(artist)

    def _animate(self, artist):
        # Its parts too: a legend's handles report their changes straight to the Axes.
        artist.set_animated(True)
        self.animated.append(artist)
        parts = [p for p in artist.findobj(include_self=False) if not p.get_animated()]
        for part in parts:
            part.set_animated(True)
        self._parts[artist] = parts

    def _unanimate(self, artist):
        for part in [artist] + self._parts.pop(artist, []):
            part.set_animated(False)
        self.animated.remove(artist)

    def close(self):
        """Disconnect, and give the animated artists back to ordinary drawing."""
        self.fig.canvas.mpl_disconnect(self._cid)
        for artist in list(self.animated):
            self._unanimate(artist)
        self.background = None
