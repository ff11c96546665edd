package macs.ofai.learning.comparison;

import macs.ofai.learning.data.types.ColorBlob;

/**
 * Compares trajectories of {@link ColorBlob}: the mean over the common time axis of the average of
 * three normalised distances, each in [0, 1]:
 * <ul>
 * <li>position: {@code r / (r + 50)} for the Euclidean distance {@code r} of the centres in pixels
 *     (one half at 50 px);</li>
 * <li>size: {@code |a−b| / max(a, b)} of the areas (0 where both are 0);</li>
 * <li>colour: the Euclidean RGB distance divided by its largest value {@code 255·√3}.</li>
 * </ul>
 */
public final class ComparatorColorBlob extends PointwiseComparator<ColorBlob> {

    /** Pixel distance at which the position term is one half. */
    public static final double POSITION_SCALE = 50.0;

    /** Default threshold. */
    public static final double DEFAULT_THRESHOLD = 0.15;

    private static final double MAX_RGB = 255.0 * Math.sqrt(3.0);

    @Override
    protected double sampleDistance(ColorBlob a, ColorBlob b) {
        double position = saturating(Math.hypot(a.x() - b.x(), a.y() - b.y()), POSITION_SCALE);
        double size = relativeDifference(a.size(), b.size());
        double dr = a.red() - b.red();
        double dg = a.green() - b.green();
        double db = a.blue() - b.blue();
        double colour = Math.sqrt(dr * dr + dg * dg + db * db) / MAX_RGB;
        return (position + size + colour) / 3.0;
    }

    @Override
    public Class<ColorBlob> getType() {
        return ColorBlob.class;
    }

    @Override
    public String getName() {
        return ColorBlob.class.getCanonicalName();
    }

    @Override
    public double getDefaultThreshold() {
        return DEFAULT_THRESHOLD;
    }
}
