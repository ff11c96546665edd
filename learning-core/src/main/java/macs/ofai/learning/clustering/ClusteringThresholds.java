package macs.ofai.learning.clustering;

import java.io.Serial;
import java.io.Serializable;
import java.util.Collections;
import java.util.Map;
import java.util.TreeMap;

import macs.ofai.learning.comparison.Comparator;

/**
 * The threshold of each Clusterer (DESIGN 5): the comparator's documented default, overridden per
 * comparator, and per channel and comparator.
 */
public final class ClusteringThresholds implements Serializable {
    @Serial
    private static final long serialVersionUID = 1L;

    private final TreeMap<String, Double> byComparator = new TreeMap<>();
    private final TreeMap<String, TreeMap<String, Double>> byChannel = new TreeMap<>();

    /** The comparators' defaults, nothing overridden. */
    public static ClusteringThresholds defaults() {
        return new ClusteringThresholds();
    }

    /** Overrides the threshold of every clusterer that uses the comparator {@code comparatorName}. */
    public ClusteringThresholds forComparator(String comparatorName, double threshold) {
        byComparator.put(comparatorName, check(threshold, comparatorName));
        return this;
    }

    /** Overrides the threshold of the clusterer of {@code trajectoryID} with {@code comparatorName}. */
    public ClusteringThresholds forChannel(String trajectoryID, String comparatorName, double threshold) {
        byChannel.computeIfAbsent(trajectoryID, k -> new TreeMap<>())
                .put(comparatorName, check(threshold, trajectoryID + "/" + comparatorName));
        return this;
    }

    private static double check(double t, String what) {
        if (!(t >= 0.0 && t <= 1.0)) {
            throw new IllegalArgumentException("threshold of " + what + ": " + t + " is outside [0, 1]");
        }
        return t;
    }

    /** The threshold for the clusterer of {@code trajectoryID} with {@code comparator}. */
    public double get(String trajectoryID, Comparator<?> comparator) {
        Map<String, Double> ch = byChannel.get(trajectoryID);
        if (ch != null && ch.containsKey(comparator.getName())) {
            return ch.get(comparator.getName());
        }
        return byComparator.getOrDefault(comparator.getName(), comparator.getDefaultThreshold());
    }

    /** The per-comparator overrides. */
    public Map<String, Double> comparatorOverrides() {
        return Collections.unmodifiableMap(byComparator);
    }

    /** The per-channel overrides: channel → comparator → threshold. */
    public Map<String, Map<String, Double>> channelOverrides() {
        return Collections.unmodifiableMap(byChannel);
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof ClusteringThresholds t && byComparator.equals(t.byComparator) && byChannel.equals(t.byChannel);
    }

    @Override
    public int hashCode() {
        return byComparator.hashCode() * 31 + byChannel.hashCode();
    }
}
