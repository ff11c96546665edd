package macs.ofai.robot.kurt2.world;

import java.util.Locale;

import macs.ofai.learning.data.types.ColorBlob;

/**
 * The camera on the Kurt2's pan-tilt unit, looking straight ahead, with the blob detection of the
 * perception system (spec 2.2.1: ColorBlob, a data structure of partner JR_DIB), simulated in a
 * {@link World}: what the robot sees of coloured things ahead.
 *
 * <p>The camera sits at the front of the hull, {@value #HEIGHT_M} m above the floor, with a
 * {@value #FIELD_OF_VIEW_DEGREES}° horizontal field of view on an image of {@value #WIDTH_PX} ×
 * {@value #HEIGHT_PX} pixels. {@value #RAYS} rays across the field, out to {@value #REACH_M} m,
 * find what is seen in each column band; a run of adjacent rays on one item whose colour is
 * saturated (the largest minus the smallest of red, green and blue at least
 * {@value #SATURATION}: grey walls make no blob) is a blob. The blob reported is the largest in the
 * image (of equal ones, the one nearer the image's centre): its centre column, its centre row (below
 * the horizon as it comes near: things stand {@value #OBJECT_HEIGHT_M} m tall), its area in pixels
 * and its colour.
 * Without a blob: the image centre, area 0, black.
 */
public final class Kurt2Camera {
    /** The image, pixels. */
    public static final int WIDTH_PX = 160;
    public static final int HEIGHT_PX = 120;
    /** The horizontal field of view, degrees. */
    public static final int FIELD_OF_VIEW_DEGREES = 60;
    /** Rays cast across the field. */
    public static final int RAYS = 33;
    /** How far the blob detection finds things, m. */
    public static final double REACH_M = 4.0;
    /** The camera's height above the floor, m. */
    public static final double HEIGHT_M = 0.3;
    /** The height things are taken to have, m (the world is flat: it says none). */
    public static final double OBJECT_HEIGHT_M = 0.4;
    /** The least spread of red, green and blue of a colour a blob is made of. */
    public static final int SATURATION = 60;

    /** The focal length, pixels. */
    private static final double FOCAL = (WIDTH_PX / 2.0) / StrictMath.tan(Math.toRadians(FIELD_OF_VIEW_DEGREES / 2.0));
    private static final double HALF_FIELD = Math.toRadians(FIELD_OF_VIEW_DEGREES / 2.0);
    private static final double STEP = 2 * HALF_FIELD / (RAYS - 1);

    /** What the camera reports without a blob. */
    public static final ColorBlob NONE = new ColorBlob(WIDTH_PX / 2.0, HEIGHT_PX / 2.0, 0, 0, 0, 0);

    private Kurt2Camera() {
    }

    /** Whether the colour 0xRRGGBB makes a blob. */
    public static boolean saturated(int rgb) {
        int r = rgb >> 16 & 0xff;
        int g = rgb >> 8 & 0xff;
        int b = rgb & 0xff;
        return Math.max(r, Math.max(g, b)) - Math.min(r, Math.min(g, b)) >= SATURATION;
    }

    /** The blob the camera of a base at (x, y) heading {@code theta} (radians) reports in {@code world}. */
    public static ColorBlob see(World world, double x, double y, double theta) {
        double ox = x + Kurt2Body.HALF_LENGTH * StrictMath.cos(theta);
        double oy = y + Kurt2Body.HALF_LENGTH * StrictMath.sin(theta);
        World.Hit[] hits = new World.Hit[RAYS];
        for (int i = 0; i < RAYS; i++) {
            // ray 0 at the image's left edge (counter-clockwise of the heading)
            hits[i] = world.raycastHit(ox, oy, theta + HALF_FIELD - i * STEP, REACH_M);
        }
        int bestFirst = -1;
        int bestLast = -1;
        double bestArea = -1;
        double bestOff = Double.POSITIVE_INFINITY;
        for (int i = 0; i < RAYS; ) {
            World.Hit h = hits[i];
            if (h == null || !saturated(h.colour())) {
                i++;
                continue;
            }
            int j = i;
            double sum = 0;
            while (j < RAYS && hits[j] != null && hits[j].item() == h.item()) {
                sum += hits[j].distance();
                j++;
            }
            double area = area(i, j - 1, sum / (j - i));
            double off = Math.abs((i + j - 1) / 2.0 - (RAYS - 1) / 2.0);
            if (area > bestArea || area == bestArea && off < bestOff) {
                bestArea = area;
                bestOff = off;
                bestFirst = i;
                bestLast = j - 1;
            }
            i = j;
        }
        if (bestFirst < 0) {
            return NONE;
        }
        double distance = 0;
        for (int i = bestFirst; i <= bestLast; i++) {
            distance += hits[i].distance();
        }
        distance /= bestLast - bestFirst + 1;
        double[] box = box(bestFirst, bestLast, distance);
        int rgb = hits[bestFirst].colour();
        return new ColorBlob(round((box[0] + box[1]) / 2), round((box[2] + box[3]) / 2), round(bestArea),
                rgb >> 16 & 0xff, rgb >> 8 & 0xff, rgb & 0xff);
    }

    /** The image box (left, right, top, bottom, pixels) of a thing seen by rays first..last at {@code distance} m. */
    private static double[] box(int first, int last, double distance) {
        double left = Math.min(HALF_FIELD, HALF_FIELD - (first - 0.5) * STEP);
        double right = Math.max(-HALF_FIELD, HALF_FIELD - (last + 0.5) * STEP);
        return new double[] {clamp(WIDTH_PX / 2.0 - FOCAL * StrictMath.tan(left), 0, WIDTH_PX),
                clamp(WIDTH_PX / 2.0 - FOCAL * StrictMath.tan(right), 0, WIDTH_PX),
                clamp(HEIGHT_PX / 2.0 - FOCAL * (OBJECT_HEIGHT_M - HEIGHT_M) / distance, 0, HEIGHT_PX),
                clamp(HEIGHT_PX / 2.0 + FOCAL * HEIGHT_M / distance, 0, HEIGHT_PX)};
    }

    /** The area of that box, pixels. */
    private static double area(int first, int last, double distance) {
        double[] b = box(first, last, distance);
        return round((b[1] - b[0]) * (b[3] - b[2]));
    }

    private static double clamp(double v, double lo, double hi) {
        return Math.max(lo, Math.min(hi, v));
    }

    private static double round(double v) {
        return Math.round(v * 10) / 10.0;
    }

    /** For messages: e.g. "blob at column 80, 1200 px, c48a45". */
    public static String describe(ColorBlob b) {
        return b.size() == 0 ? "no blob" : String.format(Locale.ROOT, "blob at column %.0f, %.0f px, %02x%02x%02x", b.x(),
                b.size(), b.red(), b.green(), b.blue());
    }
}
