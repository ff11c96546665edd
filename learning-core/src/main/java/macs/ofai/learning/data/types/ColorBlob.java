package macs.ofai.learning.data.types;

import java.io.Serializable;
import java.util.Locale;

/**
 * A colour blob seen by the camera (spec 2.2.1, a perception data structure of partner JR_DIB):
 * centre in image coordinates, area, and mean colour.
 *
 * <p>String form: {@code x=<double> y=<double> size=<double> rgb=<rrggbb>}, e.g.
 * {@code x=120.5 y=64.0 size=310.0 rgb=ff2000}.
 *
 * @param x     centre column in pixels
 * @param y     centre row in pixels
 * @param size  area in pixels, &ge; 0
 * @param red   mean red 0–255
 * @param green mean green 0–255
 * @param blue  mean blue 0–255
 */
public record ColorBlob(double x, double y, double size, int red, int green, int blue) implements Serializable {

    public ColorBlob {
        if (!Double.isFinite(x) || !Double.isFinite(y) || !Double.isFinite(size) || size < 0) {
            throw new IllegalArgumentException("ColorBlob: position and size must be finite, size >= 0");
        }
        checkChannel(red, "red");
        checkChannel(green, "green");
        checkChannel(blue, "blue");
    }

    private static void checkChannel(int v, String name) {
        if (v < 0 || v > 255) {
            throw new IllegalArgumentException("ColorBlob: " + name + " " + v + " outside 0..255");
        }
    }

    /** Parses the form {@link #toString()} writes. */
    public ColorBlob(String s) {
        this(Fields.parse(s, "ColorBlob", "x", "y", "size", "rgb"));
    }

    private ColorBlob(String[] f) {
        this(Fields.number(f[0], "ColorBlob", "x"), Fields.number(f[1], "ColorBlob", "y"),
                Fields.number(f[2], "ColorBlob", "size"), Fields.rgb(f[3], 16), Fields.rgb(f[3], 8),
                Fields.rgb(f[3], 0));
    }

    @Override
    public String toString() {
        return String.format(Locale.ROOT, "x=%s y=%s size=%s rgb=%02x%02x%02x",
                Fields.format(x), Fields.format(y), Fields.format(size), red, green, blue);
    }
}
