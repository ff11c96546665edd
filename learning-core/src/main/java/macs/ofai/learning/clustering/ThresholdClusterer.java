package macs.ofai.learning.clustering;

import java.io.Serial;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;

import macs.ofai.learning.comparison.Comparator;
import macs.ofai.learning.comparison.DistanceBatch;
import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.Part;

/**
 * Single-linkage threshold clustering (spec 5.1.1, DESIGN 5): two trajectories are in one cluster
 * iff a chain of trajectories links them with every step's distance ≤ the threshold. The result
 * never depends on the order of the input.
 *
 * <p>Clusters are numbered 0, 1, … in the order of their first member by TrajectorySet ID. A new
 * trajectory falls in the cluster of its nearest member when that distance is ≤ the threshold,
 * else in none ({@link #UNKNOWN}).
 *
 * <p>Clustering is union-find over pairs, without an N×N matrix: a pair already in one component
 * is not compared, and the comparator's {@link DistanceBatch#within} stops summing as soon as the
 * answer is certain. O(N²) comparisons in the worst case (N singletons), far fewer with few
 * clusters.
 */
public final class ThresholdClusterer implements Clusterer {
    @Serial
    private static final long serialVersionUID = 2L;

    private final String trajectoryID;
    private final Comparator<Object> comparator;
    private final Part part;
    private final double threshold;
    private final String[] setIDs;
    private final GenericTrajectory<?>[] members;
    private final int[] labels;
    private final int clusters;
    private transient GenericTrajectory<Object>[] selected;

    private ThresholdClusterer(String trajectoryID, Comparator<Object> comparator, Part part, double threshold,
                               String[] setIDs, GenericTrajectory<?>[] members, int[] labels) {
        this.trajectoryID = trajectoryID;
        this.comparator = comparator;
        this.part = part;
        this.threshold = threshold;
        this.setIDs = setIDs;
        this.members = members;
        this.labels = labels;
        int max = -1;
        for (int l : labels) {
            max = Math.max(max, l);
        }
        this.clusters = max + 1;
    }

    /**
     * Clusters the trajectories {@code members[i]} of TrajectorySets {@code setIDs[i]} (given in
     * ascending set ID order), comparing their {@code part} with {@code comparator}.
     *
     * @throws IllegalArgumentException if the IDs are not strictly ascending or lengths differ
     */
    @SuppressWarnings("unchecked")
    public static ThresholdClusterer cluster(String trajectoryID, Comparator<?> comparator, Part part, double threshold,
                                             List<String> setIDs, List<? extends GenericTrajectory<?>> members) {
        if (setIDs.size() != members.size()) {
            throw new IllegalArgumentException("clusterer '" + trajectoryID + "': " + setIDs.size()
                    + " set IDs for " + members.size() + " trajectories");
        }
        if (!(threshold >= 0.0)) {
            throw new IllegalArgumentException("clusterer '" + trajectoryID + "', " + comparator.getName()
                    + ": threshold " + threshold + " is not >= 0");
        }
        String[] ids = setIDs.toArray(String[]::new);
        for (int i = 1; i < ids.length; i++) {
            if (ids[i - 1].compareTo(ids[i]) >= 0) {
                throw new IllegalArgumentException("clusterer '" + trajectoryID + "': set IDs not strictly ascending at "
                        + ids[i]);
            }
        }
        Comparator<Object> c = (Comparator<Object>) comparator;
        List<GenericTrajectory<Object>> parts = new ArrayList<>(members.size());
        for (GenericTrajectory<?> t : members) {
            if (t.getType() != c.getType()) {
                throw new IllegalArgumentException("clusterer '" + trajectoryID + "': trajectory of "
                        + t.getType().getName() + " for comparator " + c.getName());
            }
            parts.add((GenericTrajectory<Object>) part.select(t));
        }
        int[] labels = singleLinkage(c.prepare(parts), threshold);
        // the selected parts are not kept: they would double the memory of the space; a query
        // selects them again, once
        return new ThresholdClusterer(trajectoryID, c, part, threshold, ids,
                members.toArray(GenericTrajectory<?>[]::new), labels);
    }

    /**
     * Rebuilds a clusterer from stored assignments (labels already computed), for readers.
     *
     * @throws IllegalArgumentException if labels are not numbered by first member
     */
    @SuppressWarnings("unchecked")
    public static ThresholdClusterer restore(String trajectoryID, Comparator<?> comparator, Part part, double threshold,
                                             List<String> setIDs, List<? extends GenericTrajectory<?>> members,
                                             int[] labels) {
        if (setIDs.size() != members.size() || labels.length != members.size()) {
            throw new IllegalArgumentException("clusterer '" + trajectoryID + "': sizes differ");
        }
        int next = 0;
        for (int l : labels) {
            if (l < 0 || l > next) {
                throw new IllegalArgumentException("clusterer '" + trajectoryID + "': cluster labels are not numbered "
                        + "0, 1, … by first member");
            }
            if (l == next) {
                next++;
            }
        }
        return new ThresholdClusterer(trajectoryID, (Comparator<Object>) comparator, part, threshold,
                setIDs.toArray(String[]::new), members.toArray(GenericTrajectory<?>[]::new), labels.clone());
    }

    /**
     * Single-linkage labels for the prepared trajectories: union-find over pairs within the
     * threshold, numbered by first member.
     */
    public static int[] singleLinkage(DistanceBatch batch, double threshold) {
        int n = batch.size();
        int[] parent = new int[n];
        for (int i = 0; i < n; i++) {
            parent[i] = i;
        }
        DistanceBatch.Pruning pruning = batch.pruning();
        if (pruning != null) {
            prunedPairs(batch, threshold, parent, pruning);
        } else {
            for (int i = 0; i < n; i++) {
                for (int j = i + 1; j < n; j++) {
                    link(batch, threshold, parent, i, j);
                }
            }
        }
        int[] labels = new int[n];
        int[] labelOfRoot = new int[n];
        Arrays.fill(labelOfRoot, -1);
        int next = 0;
        for (int i = 0; i < n; i++) {
            int r = find(parent, i);
            if (labelOfRoot[r] < 0) {
                labelOfRoot[r] = next++;
            }
            labels[i] = labelOfRoot[r];
        }
        return labels;
    }

    private static void link(DistanceBatch batch, double threshold, int[] parent, int i, int j) {
        int ri = find(parent, i);
        int rj = find(parent, j);
        if (ri != rj && batch.within(i, j, threshold)) {
            // the smaller root wins, so roots are first members
            if (ri < rj) {
                parent[rj] = ri;
            } else {
                parent[ri] = rj;
            }
        }
    }

    /**
     * The same components as all pairs, visiting only the pairs the pruning keys allow: sorted by
     * the first key, a sweep stops once the key difference exceeds what the largest scale allows;
     * the other keys filter the rest. A margin keeps rounding from ever dropping a pair.
     */
    private static void prunedPairs(DistanceBatch batch, double threshold, int[] parent, DistanceBatch.Pruning pr) {
        int n = batch.size();
        double[][] keys = pr.keys();
        double[] scales = pr.scales();
        double maxScale = 0;
        for (double s : scales) {
            maxScale = Math.max(maxScale, s);
        }
        double[] k0 = keys[0];
        Integer[] boxed = new Integer[n];
        for (int i = 0; i < n; i++) {
            boxed[i] = i;
        }
        java.util.Arrays.sort(boxed, (x, y) -> Double.compare(k0[x], k0[y]));
        int[] order = new int[n];
        for (int i = 0; i < n; i++) {
            order[i] = boxed[i];
        }
        final double slack = 1 + 1e-9;
        for (int a = 0; a < n; a++) {
            int i = order[a];
            double reach = threshold * (scales[i] + maxScale) * slack + 1e-12;
            for (int b = a + 1; b < n; b++) {
                int j = order[b];
                if (k0[j] - k0[i] > reach) {
                    break;
                }
                double allowed = threshold * (scales[i] + scales[j]) * slack + 1e-12;
                boolean possible = true;
                for (double[] key : keys) {
                    if (Math.abs(key[i] - key[j]) > allowed) {
                        possible = false;
                        break;
                    }
                }
                if (possible) {
                    link(batch, threshold, parent, Math.min(i, j), Math.max(i, j));
                }
            }
        }
    }

    private static int find(int[] parent, int i) {
        while (parent[i] != i) {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        return i;
    }

    @Override
    public String getTrajectoryID() {
        return trajectoryID;
    }

    @Override
    public String getComparatorName() {
        return comparator.getName();
    }

    /** The comparator used. */
    public Comparator<?> getComparator() {
        return comparator;
    }

    @Override
    public Part getPart() {
        return part;
    }

    /** The threshold of single linkage. */
    public double getThreshold() {
        return threshold;
    }

    @Override
    public int getNumberOfClusters() {
        return clusters;
    }

    /** The set IDs clustered, ascending. */
    public List<String> getSetIDs() {
        return List.of(setIDs);
    }

    /** The labels, parallel to {@link #getSetIDs()}. */
    public int[] getLabels() {
        return labels.clone();
    }

    @Override
    public Map<String, Integer> getAssignments() {
        Map<String, Integer> m = new LinkedHashMap<>();
        for (int i = 0; i < setIDs.length; i++) {
            m.put(setIDs[i], labels[i]);
        }
        return Collections.unmodifiableMap(m);
    }

    @Override
    public int clusterOf(String trajectorySetID) {
        int i = Arrays.binarySearch(setIDs, trajectorySetID);
        return i >= 0 ? labels[i] : UNKNOWN;
    }

    @Override
    @SuppressWarnings("unchecked")
    public int cluster(GenericTrajectory<?> trajectory) {
        if (trajectory == null || trajectory.getType() != comparator.getType()) {
            return UNKNOWN;
        }
        GenericTrajectory<Object> t = (GenericTrajectory<Object>) part.select(trajectory);
        GenericTrajectory<Object>[] sel = selected();
        double best = Double.POSITIVE_INFINITY;
        int label = UNKNOWN;
        for (int i = 0; i < sel.length; i++) {
            double d = comparator.compare(t, sel[i]);
            if (d < best) {
                best = d;
                label = labels[i];
                if (d == 0.0) {
                    break;
                }
            }
        }
        return best <= threshold ? label : UNKNOWN;
    }

    @SuppressWarnings("unchecked")
    private GenericTrajectory<Object>[] selected() {
        GenericTrajectory<Object>[] s = selected;
        if (s == null) {
            s = new GenericTrajectory[members.length];
            for (int i = 0; i < members.length; i++) {
                s[i] = (GenericTrajectory<Object>) part.select(members[i]);
            }
            selected = s;
        }
        return s;
    }

    /** Equal when ID, comparator, part, threshold and assignments are equal. */
    @Override
    public boolean equals(Object o) {
        return this == o || o instanceof ThresholdClusterer c && trajectoryID.equals(c.trajectoryID)
                && comparator.getName().equals(c.comparator.getName()) && part == c.part
                && Double.compare(threshold, c.threshold) == 0 && Arrays.equals(setIDs, c.setIDs)
                && Arrays.equals(labels, c.labels);
    }

    @Override
    public int hashCode() {
        return Objects.hash(trajectoryID, comparator.getName(), part, Arrays.hashCode(labels));
    }

    @Override
    public String toString() {
        return "Clusterer[" + trajectoryID + " (" + comparator.getName() + "), " + clusters + " clusters]";
    }
}
