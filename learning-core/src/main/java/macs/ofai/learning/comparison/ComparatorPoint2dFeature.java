package macs.ofai.learning.comparison;

import macs.ofai.learning.data.types.Point2dFeature;

/**
 * Compares trajectories of {@link Point2dFeature}: the mean over the common time axis of the average
 * of three normalised distances, each in [0, 1]:
 * <ul>
 * <li>position: {@code r / (r + 20)} for the Euclidean distance {@code r} in pixels (one half at
 *     20 px);</li>
 * <li>scale: {@code |a−b| / max(a, b)} (0 where both are 0);</li>
 * <li>orientation: the smallest angle between the two orientations, divided by π.</li>
 * </ul>
 */
public final class ComparatorPoint2dFeature extends PointwiseComparator<Point2dFeature> {

    /** Pixel distance at which the position term is one half. */
    public static final double POSITION_SCALE = 20.0;

    /** Default threshold. */
    public static final double DEFAULT_THRESHOLD = 0.15;

    @Override
    protected double sampleDistance(Point2dFeature a, Point2dFeature b) {
        double position = saturating(Math.hypot(a.x() - b.x(), a.y() - b.y()), POSITION_SCALE);
        double scale = relativeDifference(a.scale(), b.scale());
        double angle = Math.abs(Math.IEEEremainder(a.orientation() - b.orientation(), 2 * Math.PI));
        return (position + scale + angle / Math.PI) / 3.0;
    }

    @Override
    public Class<Point2dFeature> getType() {
        return Point2dFeature.class;
    }

    @Override
    public String getName() {
        return Point2dFeature.class.getCanonicalName();
    }

    @Override
    public double getDefaultThreshold() {
        return DEFAULT_THRESHOLD;
    }
}
