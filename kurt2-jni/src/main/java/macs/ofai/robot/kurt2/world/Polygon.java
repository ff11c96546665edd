package macs.ofai.robot.kurt2.world;

/**
 * A convex polygon in the plane (metres), vertices counter-clockwise: the footprint of a wall, an
 * obstacle, a box or the robot's hull. Overlap is the separating-axis test; a ray meets the
 * polygon where it first crosses one of its edges. Immutable.
 */
public final class Polygon {
    /** Penetration below this (m) counts as touching, not overlapping. */
    static final double EPSILON = 1e-9;

    private final double[] xs;
    private final double[] ys;
    /** The circle around the vertices, for the quick rejections. */
    private final double cx;
    private final double cy;
    private final double radius;

    private Polygon(double[] xs, double[] ys) {
        this.xs = xs;
        this.ys = ys;
        double mx = 0;
        double my = 0;
        for (int i = 0; i < xs.length; i++) {
            mx += xs[i];
            my += ys[i];
        }
        mx /= xs.length;
        my /= ys.length;
        double r = 0;
        for (int i = 0; i < xs.length; i++) {
            r = Math.max(r, StrictMath.hypot(xs[i] - mx, ys[i] - my));
        }
        this.cx = mx;
        this.cy = my;
        this.radius = r;
    }

    /**
     * The rectangle of {@code width} (across) by {@code depth} (along its heading) centred on
     * (cx, cy) and turned by {@code heading} radians counter-clockwise from the x axis.
     *
     * @throws IllegalArgumentException when a side is not positive and finite
     */
    public static Polygon rectangle(double cx, double cy, double width, double depth, double heading) {
        if (!(width > 0) || !(depth > 0) || !Double.isFinite(width) || !Double.isFinite(depth)) {
            throw new IllegalArgumentException("a rectangle needs positive sides, not " + width + " x " + depth);
        }
        double c = StrictMath.cos(heading);
        double s = StrictMath.sin(heading);
        double hd = depth / 2;
        double hw = width / 2;
        double[][] local = {{hd, -hw}, {hd, hw}, {-hd, hw}, {-hd, -hw}};
        double[] xs = new double[4];
        double[] ys = new double[4];
        for (int i = 0; i < 4; i++) {
            xs[i] = cx + local[i][0] * c - local[i][1] * s;
            ys[i] = cy + local[i][0] * s + local[i][1] * c;
        }
        return new Polygon(xs, ys);
    }

    /** Sides of the polygon that stands for a circle. */
    public static final int CIRCLE_SIDES = 24;

    /**
     * The regular {@value #CIRCLE_SIDES}-gon around the circle of {@code diameter} centred on
     * (cx, cy): a round obstacle (its faces touch the circle).
     *
     * @throws IllegalArgumentException when the diameter is not positive and finite
     */
    public static Polygon circle(double cx, double cy, double diameter) {
        if (!(diameter > 0) || !Double.isFinite(diameter)) {
            throw new IllegalArgumentException("a circle needs a positive diameter, not " + diameter);
        }
        double r = diameter / 2 / StrictMath.cos(Math.PI / CIRCLE_SIDES);
        double[] xs = new double[CIRCLE_SIDES];
        double[] ys = new double[CIRCLE_SIDES];
        for (int i = 0; i < CIRCLE_SIDES; i++) {
            double a = 2 * Math.PI * i / CIRCLE_SIDES;
            xs[i] = cx + r * StrictMath.cos(a);
            ys[i] = cy + r * StrictMath.sin(a);
        }
        return new Polygon(xs, ys);
    }

    /** The axis-parallel rectangle with corners (x0, y0) and (x1, y1), in any order. */
    public static Polygon box(double x0, double y0, double x1, double y1) {
        return rectangle((x0 + x1) / 2, (y0 + y1) / 2, Math.abs(y1 - y0), Math.abs(x1 - x0), 0);
    }

    /** This polygon moved by (dx, dy). */
    public Polygon translated(double dx, double dy) {
        double[] x = xs.clone();
        double[] y = ys.clone();
        for (int i = 0; i < x.length; i++) {
            x[i] += dx;
            y[i] += dy;
        }
        return new Polygon(x, y);
    }

    /** The number of vertices. */
    public int size() {
        return xs.length;
    }

    /** The x of vertex {@code i}. */
    public double x(int i) {
        return xs[i];
    }

    /** The y of vertex {@code i}. */
    public double y(int i) {
        return ys[i];
    }

    /** The centre of the vertices. */
    public double[] centre() {
        return new double[] {cx, cy};
    }

    /** Whether the two polygons share an area (touching edges do not count). */
    public boolean overlaps(Polygon o) {
        if (StrictMath.hypot(cx - o.cx, cy - o.cy) >= radius + o.radius) {
            return false;
        }
        return !separated(this, o) && !separated(o, this);
    }

    /** Whether an edge normal of {@code a} separates the two. */
    private static boolean separated(Polygon a, Polygon b) {
        int n = a.xs.length;
        for (int i = 0; i < n; i++) {
            int j = (i + 1) % n;
            double nx = a.ys[j] - a.ys[i];
            double ny = a.xs[i] - a.xs[j];
            double len = StrictMath.hypot(nx, ny);
            nx /= len;
            ny /= len;
            double aMin = Double.POSITIVE_INFINITY;
            double aMax = Double.NEGATIVE_INFINITY;
            for (int k = 0; k < n; k++) {
                double p = a.xs[k] * nx + a.ys[k] * ny;
                aMin = Math.min(aMin, p);
                aMax = Math.max(aMax, p);
            }
            double bMin = Double.POSITIVE_INFINITY;
            double bMax = Double.NEGATIVE_INFINITY;
            for (int k = 0; k < b.xs.length; k++) {
                double p = b.xs[k] * nx + b.ys[k] * ny;
                bMin = Math.min(bMin, p);
                bMax = Math.max(bMax, p);
            }
            if (aMax - bMin <= EPSILON || bMax - aMin <= EPSILON) {
                return true;
            }
        }
        return false;
    }

    /** Whether the point lies inside (or on the boundary). */
    public boolean contains(double px, double py) {
        int n = xs.length;
        for (int i = 0; i < n; i++) {
            int j = (i + 1) % n;
            double cross = (xs[j] - xs[i]) * (py - ys[i]) - (ys[j] - ys[i]) * (px - xs[i]);
            if (cross < -EPSILON) {
                return false;
            }
        }
        return true;
    }

    /**
     * The distance along the ray from (ox, oy) in the unit direction (dx, dy) to the first edge it
     * meets: 0 when the origin lies inside, {@link Double#POSITIVE_INFINITY} when it misses.
     */
    public double raycast(double ox, double oy, double dx, double dy) {
        // The ray misses the bounding circle: it misses the polygon.
        double wx = cx - ox;
        double wy = cy - oy;
        double along = wx * dx + wy * dy;
        double across = wx * dy - wy * dx;
        if (Math.abs(across) > radius || along < -radius) {
            return Double.POSITIVE_INFINITY;
        }
        if (contains(ox, oy)) {
            return 0;
        }
        double best = Double.POSITIVE_INFINITY;
        int n = xs.length;
        for (int i = 0; i < n; i++) {
            int j = (i + 1) % n;
            double ex = xs[j] - xs[i];
            double ey = ys[j] - ys[i];
            double denom = dx * ey - dy * ex;
            if (Math.abs(denom) < 1e-15) {
                continue; // parallel to the edge
            }
            double vx = xs[i] - ox;
            double vy = ys[i] - oy;
            double t = (vx * ey - vy * ex) / denom;
            double u = (vx * dy - vy * dx) / denom;
            if (t >= 0 && u >= -1e-12 && u <= 1 + 1e-12) {
                best = Math.min(best, t);
            }
        }
        return best;
    }

    @Override
    public String toString() {
        StringBuilder b = new StringBuilder("Polygon[");
        for (int i = 0; i < xs.length; i++) {
            b.append(i == 0 ? "" : ", ").append(String.format(java.util.Locale.ROOT, "(%.3f, %.3f)", xs[i], ys[i]));
        }
        return b.append(']').toString();
    }
}
