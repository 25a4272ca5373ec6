"""Small tables of numbers with units, shown the same way in every notebook.

A :class:`Table` prints as aligned text (what nbval compares) and renders as HTML in JupyterLab
and Voila. Units go in the column headings; a dimensionless column says "(-)".
"""

import html

import numpy as np

__all__ = ["Table", "modal_table"]


class Table:
    """Columns of numbers (or strings) under headings that carry their units.

    Parameters
    ----------
    columns : dict
        Heading -> sequence of values (all the same length).
    digits : int
        Decimals for floats.
    title : str, optional

    Examples
    --------
    >>> print(Table({"mode": [1, 2], "omega_n (rad/s)": [1.45145, 2.65917]}, digits=4))
    mode  omega_n (rad/s)
       1           1.4514
       2           2.6592
    """

    def __init__(self, columns, digits=4, title=None):
        lengths = {len(v) for v in columns.values()}
        if len(lengths) > 1:
            raise ValueError(f"columns must all have the same length, got {sorted(lengths)}")
        self.columns = {k: list(v) for k, v in columns.items()}
        self.digits = digits
        self.title = title

    def _cell(self, v):
        if isinstance(v, str):
            return v
        if isinstance(v, (int, np.integer)):
            return str(int(v))
        v = float(v)
        if np.isinf(v):
            return "inf"
        if np.isnan(v):
            return "nan"
        s = f"{v:.{self.digits}f}"
        return "0." + "0" * self.digits if s.strip("-0.") == "" else s

    def rows(self):
        """The headings and the rows of formatted cells.

        Returns
        -------
        heads : list of str
        rows : list of list of str
        """
        heads = list(self.columns)
        n = len(next(iter(self.columns.values()))) if heads else 0
        return heads, [[self._cell(self.columns[h][i]) for h in heads] for i in range(n)]

    def __str__(self):
        heads, rows = self.rows()
        widths = [max([len(h)] + [len(r[j]) for r in rows]) for j, h in enumerate(heads)]
        lines = [self.title] if self.title else []
        lines.append("  ".join(h.rjust(w) for h, w in zip(heads, widths)).rstrip())
        lines += ["  ".join(c.rjust(w) for c, w in zip(r, widths)) for r in rows]
        return "\n".join(lines)

    __repr__ = __str__

    def _repr_html_(self):
        heads, rows = self.rows()
        cap = f"<caption>{html.escape(self.title)}</caption>" if self.title else ""
        th = "".join(f"<th>{html.escape(h)}</th>" for h in heads)
        body = "".join("<tr>" + "".join(f"<td style='text-align:right'>{html.escape(c)}</td>"
                                        for c in r) + "</tr>" for r in rows)
        return f"<table>{cap}<thead><tr>{th}</tr></thead><tbody>{body}</tbody></table>"


def modal_table(modal, digits=4, title=None):
    """The report's Table 2, with correct units: omega_n, zeta, 2 zeta omega_n, omega_d.

    Modes with zeta >= 1 are labelled (critically damped or over-damped: no oscillation).

    Parameters
    ----------
    modal : ModalAnalysis
        From :func:`vibelib.modal_analysis`.
    digits : int
        Decimals shown.
    title : str, optional

    Returns
    -------
    Table
    """
    kind = []
    for z in modal.zeta:
        if np.isclose(z, 1.0, rtol=1e-9, atol=0):
            kind.append("critical")
        elif z > 1:
            kind.append("over-damped")
        elif z > 0:
            kind.append("under-damped")
        else:
            kind.append("undamped")
    return Table({"mode": list(range(1, modal.n + 1)),
                  "omega_n (rad/s)": modal.omega_n,
                  "zeta (-)": modal.zeta,
                  "2 zeta omega_n (1/s)": modal.damping_factor,
                  "omega_d (rad/s)": modal.omega_d,
                  "motion": kind}, digits=digits, title=title)
