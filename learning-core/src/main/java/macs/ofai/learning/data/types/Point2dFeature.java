package macs.ofai.learning.data.types;

import java.io.Serializable;

/**
 * A point feature in the image (spec 2.2.1, a perception data structure of partner JR_DIB): its
 * position, scale and orientation, as a keypoint detector reports them.
 *
 * <p>String form: {@code x=<double> y=<double> scale=<double> orientation=<radians>}.
 *
 * @param x           column in pixels
 * @param y           row in pixels
 * @param scale       detection scale in pixels, &ge; 0
 * @param orientation dominant orientation in radians
 */
public record Point2dFeature(double x, double y, double scale, double orientation) implements Serializable {

    public Point2dFeature {
        if (!Double.isFinite(x) || !Double.isFinite(y) || !Double.isFinite(scale) || scale < 0
                || !Double.isFinite(orientation)) {
            throw new IllegalArgumentException("Point2dFeature: values must be finite, scale >= 0");
        }
    }

    /** Parses the form {@link #toString()} writes. */
    public Point2dFeature(String s) {
        this(Fields.parse(s, "Point2dFeature", "x", "y", "scale", "orientation"));
    }

    private Point2dFeature(String[] f) {
        this(Fields.number(f[0], "Point2dFeature", "x"), Fields.number(f[1], "Point2dFeature", "y"),
                Fields.number(f[2], "Point2dFeature", "scale"),
                Fields.number(f[3], "Point2dFeature", "orientation"));
    }

    @Override
    public String toString() {
        return "x=" + Fields.format(x) + " y=" + Fields.format(y) + " scale=" + Fields.format(scale)
                + " orientation=" + Fields.format(orientation);
    }
}
