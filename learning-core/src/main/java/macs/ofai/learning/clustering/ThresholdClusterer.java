package macs.ofai.learning.clustering;

import java.io.Serial;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.concurrent.ForkJoinPool;
import java.util.concurrent.ForkJoinTask;

import macs.ofai.learning.comparison.Comparator;
import macs.ofai.learning.comparison.DistanceBatch;
import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.internal.ChunkedArray;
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
 * <p>Clustering needs no N×N matrix: each trajectory in turn is tested against the clusters of
 * those before it, a cluster it has joined is not compared again, a cluster whose summary
 * ({@link DistanceBatch#groupBounds}) rules it out is skipped whole, and the comparator's
 * {@link DistanceBatch#within} stops summing as soon as the answer is certain. O(N·C) tests for
 * C clusters when summaries rule out the others; O(N²) in the worst case (N singletons).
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
    public static ThresholdClusterer cluster(String trajectoryID, Comparator<?> comparator, Part part, double threshold,
                                             List<String> setIDs, List<? extends GenericTrajectory<?>> members) {
        return cluster(trajectoryID, comparator, part, threshold, setIDs, members, null);
    }

    /** {@link #cluster} with the bound checks split over {@code pool} (null: in the calling thread). */
    @SuppressWarnings("unchecked")
    static ThresholdClusterer cluster(String trajectoryID, Comparator<?> comparator, Part part, double threshold,
                                      List<String> setIDs, List<? extends GenericTrajectory<?>> members,
                                      ForkJoinPool pool) {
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
        int[] labels = singleLinkage(c.prepare(parts), threshold, pool);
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
        if (!(threshold >= 0.0 && threshold <= 1.0)) {
            throw new IllegalArgumentException("clusterer '" + trajectoryID + "': threshold " + threshold
                    + " is outside [0, 1]");
        }
        for (int i = 1; i < setIDs.size(); i++) {
            if (setIDs.get(i - 1).compareTo(setIDs.get(i)) >= 0) {
                throw new IllegalArgumentException("clusterer '" + trajectoryID + "': TrajectorySet IDs are not"
                        + " strictly ascending at '" + setIDs.get(i) + "'");
            }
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

    /** Summaries that rule nothing out, for batches without bounds of their own. */
    private static final DistanceBatch.GroupBounds NO_BOUNDS = new DistanceBatch.GroupBounds() {
        @Override
        public Object summary(int i) {
            return null;
        }

        @Override
        public Object merge(Object into, Object other) {
            return null;
        }

        @Override
        public boolean mayBeWithin(int i, Object summary, double threshold) {
            return true;
        }
    };

    /**
     * Single-linkage labels for the prepared trajectories, numbered by first member: the
     * connected components of the graph of pairs within the threshold. One thread.
     */
    public static int[] singleLinkage(DistanceBatch batch, double threshold) {
        return singleLinkage(batch, threshold, null);
    }

    /**
     * {@link #singleLinkage(DistanceBatch, double)} with the tests of each trajectory against the
     * clusters before it split over {@code threads} threads where there are many clusters; the
     * labels are the same as with one thread.
     *
     * @throws IllegalArgumentException if {@code threads < 1}
     */
    public static int[] singleLinkage(DistanceBatch batch, double threshold, int threads) {
        if (threads < 1) {
            throw new IllegalArgumentException("threads: " + threads + " is not >= 1");
        }
        if (threads == 1) {
            return singleLinkage(batch, threshold, null);
        }
        ForkJoinPool pool = new ForkJoinPool(threads);
        try {
            return pool.invoke(ForkJoinTask.adapt(() -> singleLinkage(batch, threshold, pool)));
        } finally {
            pool.shutdown();
        }
    }

    /** Single linkage, splitting the tests over {@code pool} (null: in the calling thread). */
    static int[] singleLinkage(DistanceBatch batch, double threshold, ForkJoinPool pool) {
        DistanceBatch.GroupBounds groups = batch.groupBounds();
        return numberByFirstMember(new GroupLinkage(batch, threshold, groups != null ? groups : NO_BOUNDS, pool).run());
    }

    /**
     * Single linkage against whole clusters: each trajectory in turn is tested against every
     * cluster of the trajectories before it; a cluster whose summary rules it out is skipped whole,
     * otherwise its members are tried until one is within the threshold, and every cluster it links
     * to is merged into the first of them. Every pair within the threshold still ends in one
     * cluster: the summary never rules out a cluster holding such a partner.
     *
     * <p>Whether a trajectory links to a cluster depends only on the trajectory and the cluster,
     * not on the other tests of that step; so with many live clusters the tests are split into
     * ranges run on the pool, and the merges follow in the order of the live list — the result
     * is that of one thread.
     */
    private static final class GroupLinkage {
        /** Live clusters from which one trajectory's tests are split over the pool. */
        private static final int SPLIT_FROM = 512;
        /** The least number of clusters a split range tests. */
        private static final int RANGE = 256;

        private final DistanceBatch batch;
        private final double threshold;
        private final DistanceBatch.GroupBounds g;
        private final ForkJoinPool pool;
        private final int[] component;
        private final List<int[]> members = new ArrayList<>(); // [size, m0, m1, …] grown on demand
        private final List<Object> summaries = new ArrayList<>();
        private int[] live = new int[16];
        private int liveCount;
        private boolean[] links = new boolean[16];

        GroupLinkage(DistanceBatch batch, double threshold, DistanceBatch.GroupBounds g, ForkJoinPool pool) {
            this.batch = batch;
            this.threshold = threshold;
            this.g = g;
            this.pool = pool;
            this.component = new int[batch.size()];
        }

        /** Whether trajectory i is within the threshold of some member of cluster c. */
        private boolean links(int i, int c) {
            if (!g.mayBeWithin(i, summaries.get(c), threshold)) {
                return false;
            }
            int[] ms = members.get(c);
            for (int k = 1; k <= ms[0]; k++) {
                if (batch.within(ms[k], i, threshold)) {
                    return true;
                }
            }
            return false;
        }

        /** Fills {@code links[from..to)} for the live clusters at those positions. */
        private void test(int i, int from, int to) {
            for (int li = from; li < to; li++) {
                links[li] = links(i, live[li]);
            }
        }

        private void testAll(int i) {
            if (links.length < liveCount) {
                links = new boolean[Math.max(liveCount, links.length * 2)];
            }
            // one range a thread: a range not taken by another thread is run by the caller itself
            int parts = pool == null ? 1 : Math.min(pool.getParallelism(), liveCount / RANGE);
            if (liveCount < SPLIT_FROM || parts < 2) {
                test(i, 0, liveCount);
                return;
            }
            int count = liveCount;
            List<ForkJoinTask<?>> tasks = new ArrayList<>(parts);
            for (int p = 0; p < parts; p++) {
                int from = (int) ((long) p * count / parts);
                int to = (int) ((long) (p + 1) * count / parts);
                tasks.add(ForkJoinTask.adapt(() -> test(i, from, to)));
            }
            if (ForkJoinTask.inForkJoinPool() && ForkJoinTask.getPool() == pool) {
                ForkJoinTask.invokeAll(tasks);
            } else {
                pool.invoke(ForkJoinTask.adapt(() -> ForkJoinTask.invokeAll(tasks)));
            }
        }

        int[] run() {
            int n = batch.size();
            for (int i = 0; i < n; i++) {
                Object own = g.summary(i);
                testAll(i);
                int joined = -1;
                int kept = 0;
                for (int li = 0; li < liveCount; li++) {
                    int c = live[li];
                    if (!links[li]) {
                        live[kept++] = c;
                    } else if (joined < 0) {
                        joined = c;
                        live[kept++] = c;
                    } else {
                        // i links two clusters: merge c into the one i joined
                        int[] into = members.get(joined);
                        int[] from = members.get(c);
                        int[] grown = Arrays.copyOf(into, into[0] + from[0] + 1);
                        System.arraycopy(from, 1, grown, into[0] + 1, from[0]);
                        grown[0] = into[0] + from[0];
                        for (int k = 1; k <= from[0]; k++) {
                            component[from[k]] = joined;
                        }
                        members.set(joined, grown);
                        summaries.set(joined, g.merge(summaries.get(joined), summaries.get(c)));
                        members.set(c, null);
                        summaries.set(c, null);
                    }
                }
                liveCount = kept;
                if (joined < 0) {
                    joined = members.size();
                    members.add(new int[] {0, 0, 0, 0, 0});
                    summaries.add(own);
                    if (liveCount == live.length) {
                        live = Arrays.copyOf(live, live.length * 2);
                    }
                    live[liveCount++] = joined;
                } else {
                    summaries.set(joined, g.merge(summaries.get(joined), own));
                }
                int[] ms = members.get(joined);
                if (ms[0] + 1 >= ms.length) {
                    ms = Arrays.copyOf(ms, ms.length * 2);
                    members.set(joined, ms);
                }
                ms[++ms[0]] = i;
                component[i] = joined;
            }
            return component;
        }
    }

    /** Labels 0, 1, … in the order of each component's first member. */
    private static int[] numberByFirstMember(int[] component) {
        java.util.Map<Integer, Integer> label = new java.util.HashMap<>();
        int[] out = new int[component.length];
        for (int i = 0; i < component.length; i++) {
            out[i] = label.computeIfAbsent(component[i], k -> label.size());
        }
        return out;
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

    /**
     * The cluster of {@code trajectory} of TrajectorySet {@code setID}: where it is the very
     * trajectory clustered under that ID (equal to it), its learned cluster without any
     * comparison — what {@link #cluster(GenericTrajectory)} gives too, since it is at distance 0 of
     * itself; otherwise {@link #cluster(GenericTrajectory)}.
     */
    public int cluster(String setID, GenericTrajectory<?> trajectory) {
        requireAttached();
        int i = Arrays.binarySearch(setIDs, setID);
        if (i >= 0 && (members[i] == trajectory || members[i].equals(trajectory))) {
            return labels[i];
        }
        return cluster(trajectory);
    }

    @Override
    @SuppressWarnings("unchecked")
    public int cluster(GenericTrajectory<?> trajectory) {
        requireAttached();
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
        return "Clusterer[" + trajectoryID + " (" + comparator.getName() + "), " + clusters
                + (clusters == 1 ? " cluster]" : " clusters]");
    }

    /**
     * This Clusterer without its members' trajectories (its set IDs and labels kept): what travels
     * where the receiver holds the trajectories itself (the narrow calls of the learning modules,
     * DESIGN 9). A detached Clusterer answers {@link #clusterOf} and {@link #getAssignments}; it
     * compares nothing until {@link #attach}ed.
     */
    public ThresholdClusterer detached() {
        return members == null ? this : new ThresholdClusterer(trajectoryID, comparator, part, threshold, setIDs, null,
                labels);
    }

    /** Whether this Clusterer lacks its members' trajectories ({@link #detached}). */
    public boolean isDetached() {
        return members == null;
    }

    /**
     * This Clusterer with its members' trajectories taken from {@code space} (its sets by ID, each
     * one's trajectory of this Clusterer's ID); itself where it is not detached.
     *
     * @throws IllegalArgumentException where the space lacks a member set or its trajectory
     */
    public ThresholdClusterer attach(macs.ofai.learning.data.ApplicationSpace space) {
        if (members != null) {
            return this;
        }
        GenericTrajectory<?>[] ms = new GenericTrajectory<?>[setIDs.length];
        for (int i = 0; i < setIDs.length; i++) {
            macs.ofai.learning.data.TrajectorySet set = space.getTrajectorySet(setIDs[i]);
            GenericTrajectory<?> t = set == null ? null : set.getTrajectory(trajectoryID);
            if (t == null) {
                throw new IllegalArgumentException("clusterer '" + trajectoryID + "': ApplicationSpace '" + space.getID()
                        + "' has no " + (set == null ? "TrajectorySet '" + setIDs[i] + "'"
                        : "trajectory '" + trajectoryID + "' in TrajectorySet '" + setIDs[i] + "'") + " to attach");
            }
            ms[i] = t;
        }
        return new ThresholdClusterer(trajectoryID, comparator, part, threshold, setIDs, ms, labels);
    }

    private void requireAttached() {
        if (members == null) {
            throw new IllegalStateException("clusterer '" + trajectoryID + "' was sent without its trajectories"
                    + " (detached): attach it to its ApplicationSpace before comparing with it");
        }
    }

    /**
     * The serial form: a proxy whose arrays travel in chunks ({@link ChunkedArray}) and which is
     * restored through {@link #restore}, so a stream is checked as a stored file is.
     */
    @Serial
    private Object writeReplace() {
        return new SerialForm(trajectoryID, comparator, part, threshold, ChunkedArray.of(setIDs),
                ChunkedArray.of(members == null ? new GenericTrajectory<?>[0] : members), ChunkedArray.of(labels),
                members == null);
    }

    /**
     * The direct serial form that releases before the chunked one wrote (an old affordance store
     * being imported): its fields, read under the stream's filter, are checked as {@link #restore}
     * checks, and a checked copy takes the place of the object read.
     */
    @Serial
    private Object readResolve() throws java.io.InvalidObjectException {
        try {
            return restore(java.util.Objects.requireNonNull(trajectoryID, "trajectory ID"),
                    java.util.Objects.requireNonNull(comparator, "comparator"), java.util.Objects.requireNonNull(part, "part"),
                    threshold, java.util.Arrays.asList(setIDs), java.util.Arrays.asList(members), labels);
        } catch (RuntimeException e) {
            throw new java.io.InvalidObjectException("corrupt ThresholdClusterer: " + e.getMessage());
        }
    }

    private record SerialForm(String trajectoryID, Comparator<?> comparator, Part part, double threshold,
                              ChunkedArray setIDs, ChunkedArray members, ChunkedArray labels, boolean detached)
            implements java.io.Serializable {
        @Serial
        private static final long serialVersionUID = 1L;

        @Serial
        private Object readResolve() throws java.io.ObjectStreamException {
            try {
                Object[] ids = setIDs.get(Object[].class, Integer.MAX_VALUE);
                Object[] ms = members.get(Object[].class, ids.length);
                int[] ls = labels.get(int[].class, ids.length);
                if (detached) {
                    if (ms.length != 0) {
                        throw new IllegalArgumentException("a detached clusterer with members");
                    }
                    List<String> idList = new java.util.ArrayList<>(ids.length);
                    for (Object o : ids) {
                        idList.add((String) java.util.Objects.requireNonNull(o, "set ID"));
                    }
                    List<GenericTrajectory<?>> none = java.util.Collections.nCopies(ids.length, null);
                    return restore(java.util.Objects.requireNonNull(trajectoryID, "trajectory ID"),
                            java.util.Objects.requireNonNull(comparator, "comparator"),
                            java.util.Objects.requireNonNull(part, "part"), threshold, idList, none, ls).detached();
                }
                List<String> idList = new java.util.ArrayList<>(ids.length);
                List<GenericTrajectory<?>> memberList = new java.util.ArrayList<>(ms.length);
                for (Object o : ids) {
                    idList.add((String) java.util.Objects.requireNonNull(o, "set ID"));
                }
                for (Object o : ms) {
                    memberList.add((GenericTrajectory<?>) java.util.Objects.requireNonNull(o, "member"));
                }
                return restore(java.util.Objects.requireNonNull(trajectoryID, "trajectory ID"),
                        java.util.Objects.requireNonNull(comparator, "comparator"), java.util.Objects.requireNonNull(part, "part"),
                        threshold, idList, memberList, ls);
            } catch (RuntimeException e) {
                throw new java.io.InvalidObjectException("corrupt ThresholdClusterer: " + e.getMessage());
            }
        }
    }
}
