package macs.ofai.robot.kurt2.behaviour;

import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;

/**
 * How well applications cover the floor: the number of applications that began in each
 * {@value #CELL_M} m square cell of the world. An exploration that wedges itself somewhere shows as
 * one cell holding a large share ({@link #largestShare()}). Not thread-safe.
 */
public final class Coverage {
    /** The side of a cell, m. */
    public static final double CELL_M = 0.2;

    private final Map<String, Long> counts = new TreeMap<>();
    private long total;

    /** The cell of (x, y): {@code column,row}, each ⌊coordinate / {@value #CELL_M}⌋. */
    public static String cell(double x, double y) {
        return (long) Math.floor(x / CELL_M) + "," + (long) Math.floor(y / CELL_M);
    }

    /** Counts an application that began at (x, y). */
    public void add(double x, double y) {
        counts.merge(cell(x, y), 1L, Long::sum);
        total++;
    }

    /** Counts an application that began in {@code cell} (as {@link #cell} writes it). */
    public void add(String cell) {
        counts.merge(cell, 1L, Long::sum);
        total++;
    }

    /** The applications counted. */
    public long total() {
        return total;
    }

    /** The cells with at least one application. */
    public int cells() {
        return counts.size();
    }

    /** The cell holding the most applications (the first in order on a tie), or null before any. */
    public String fullestCell() {
        String best = null;
        long most = 0;
        for (Map.Entry<String, Long> e : counts.entrySet()) {
            if (e.getValue() > most) {
                most = e.getValue();
                best = e.getKey();
            }
        }
        return best;
    }

    /** The share of the applications in the fullest cell, 0 before any. */
    public double largestShare() {
        String c = fullestCell();
        return c == null ? 0 : counts.get(c) / (double) total;
    }

    /** E.g. "300 applications in 87 cells of 20 cm; the fullest (17,23) holds 2.3 %". */
    public String summary() {
        if (total == 0) {
            return "no applications yet";
        }
        return String.format(Locale.ROOT, "%d application%s in %d cell%s of %.0f cm; the fullest (%s) holds %.1f %%", total,
                total == 1 ? "" : "s", cells(), cells() == 1 ? "" : "s", CELL_M * 100, fullestCell(), 100 * largestShare());
    }
}
