package macs.ofai.learning.partitioning;

import java.io.Serializable;
import java.util.Collections;
import java.util.SortedSet;
import java.util.TreeSet;
import java.util.stream.Collectors;

/**
 * A node of the dependency graph (spec 5.1.2, 5.1.4): a trajectory ID, a comparator, and one or —
 * after summarising — several clusters of that (ID, comparator)'s Clusterer.
 *
 * @param trajectoryID   the trajectory ID
 * @param comparatorName the comparator's display name
 * @param clusters       the clusters, at least one
 */
public record DependencyNode(String trajectoryID, String comparatorName, SortedSet<Integer> clusters)
        implements Serializable, Comparable<DependencyNode> {

    public DependencyNode {
        if (clusters.isEmpty()) {
            throw new IllegalArgumentException("a node needs at least one cluster");
        }
        clusters = Collections.unmodifiableSortedSet(new TreeSet<>(clusters));
    }

    /** A node of one cluster. */
    public static DependencyNode of(String trajectoryID, String comparatorName, int cluster) {
        return new DependencyNode(trajectoryID, comparatorName, new TreeSet<>(java.util.Set.of(cluster)));
    }

    /** The Clusterer's label, as in spec figure 3: "Channel A (java.lang.Double-Area)". */
    public String clustererLabel() {
        return trajectoryID + " (" + comparatorName + ")";
    }

    /** "Channel A (java.lang.Double-Area): 0,1". */
    public String label() {
        return clustererLabel() + ": " + clusters.stream().map(String::valueOf).collect(Collectors.joining(","));
    }

    @Override
    public int compareTo(DependencyNode o) {
        int c = trajectoryID.compareTo(o.trajectoryID);
        if (c != 0) {
            return c;
        }
        c = comparatorName.compareTo(o.comparatorName);
        if (c != 0) {
            return c;
        }
        var a = clusters.iterator();
        var b = o.clusters.iterator();
        while (a.hasNext() && b.hasNext()) {
            c = Integer.compare(a.next(), b.next());
            if (c != 0) {
                return c;
            }
        }
        return Boolean.compare(a.hasNext(), b.hasNext());
    }

    @Override
    public String toString() {
        return label();
    }
}
