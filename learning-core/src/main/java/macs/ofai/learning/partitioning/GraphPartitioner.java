package macs.ofai.learning.partitioning;

import java.io.IOException;
import java.io.ObjectInputStream;
import java.io.Serial;
import java.time.Instant;
import java.util.ArrayList;
import java.util.Collections;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Set;
import java.util.SortedSet;
import java.util.TreeSet;
import java.util.function.Consumer;

import macs.ofai.learning.clustering.Clusterer;
import macs.ofai.learning.clustering.ClusteringThresholds;
import macs.ofai.learning.clustering.ThresholdClusterer;
import macs.ofai.learning.clustering.TrajectoryClusterer;
import macs.ofai.learning.comparison.ComparatorFactory;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.data.TrajectorySet;

/**
 * The partitioner of spec section 5 (5.1–5.4): clusters every trajectory ID with every comparator
 * of its type, builds the dependency graph of the clusters, summarises it and takes its Dependency
 * Sub-Graphs (DSGs) as the partitions, in the reading DESIGN 6 fixes (see {@link DependencyGraph}).
 *
 * <p>Options (DESIGN 6 rule 6): {@code ActionRelatedChannels} — DSGs without a node of one of these
 * trajectory IDs are erased (default: none, keep all); {@code MinimumSupport} — the least number of
 * TrajectorySets a DSG must describe (default 2). Thresholds of the Clusterers: see
 * {@link ClusteringThresholds}.
 *
 * <p>Run-time option: {@link #threads} — how many threads cluster (default: every core); it
 * changes no result and is not stored.
 *
 * <p>Query (spec 5.1.6): a TrajectorySet fulfils a DSG iff, for every node, the node's Clusterer
 * puts the set's trajectory in one of the node's clusters.
 *
 * <p>Cost: clustering dominates (see {@link ThresholdClusterer}); the graph is O(C²·N) for C
 * Clusterers and N TrajectorySets.
 */
public final class GraphPartitioner implements Partitioner {
    @Serial
    private static final long serialVersionUID = 2L;

    /** Default of {@code MinimumSupport}. */
    public static final int DEFAULT_MINIMUM_SUPPORT = 2;

    private final Part part;
    private final ClusteringThresholds thresholds;
    private final SortedSet<String> actionRelatedChannels;
    private final int minimumSupport;
    private final Set<String> comparatorPackages;

    private List<ThresholdClusterer> clusterers = List.of();
    private List<DependencySubGraph> dsgs = List.of();
    private Provenance provenance;
    private transient DependencyGraph graph;
    private transient Map<String, Clusterer> clustererByKey;
    private transient Consumer<String> progress;
    /** Threads of the clustering; 0 for the default (not learned state: not stored, not compared). */
    private transient int threads;

    /**
     * What made the learned state: the application space, how many sets, when.
     *
     * @param applicationSpaceID the space partitioned
     * @param trajectorySets     the number of TrajectorySets
     * @param created            when the partitioning ran
     */
    public record Provenance(String applicationSpaceID, int trajectorySets, Instant created) implements java.io.Serializable { }

    /** A partitioner of {@code part} with the default options. */
    public GraphPartitioner(Part part) {
        this(part, ClusteringThresholds.defaults(), Set.of(), DEFAULT_MINIMUM_SUPPORT, Set.of());
    }

    /** The default: Part POST (spec 5.4). */
    public GraphPartitioner() {
        this(Part.POST);
    }

    /**
     * A partitioner with every option.
     *
     * @param comparatorPackages packages besides the default whose comparators are used
     * @throws IllegalArgumentException if {@code minimumSupport < 1}
     */
    public GraphPartitioner(Part part, ClusteringThresholds thresholds, Set<String> actionRelatedChannels,
                            int minimumSupport, Set<String> comparatorPackages) {
        this.part = Objects.requireNonNull(part, "part");
        this.thresholds = Objects.requireNonNull(thresholds, "thresholds");
        this.actionRelatedChannels = Collections.unmodifiableSortedSet(new TreeSet<>(actionRelatedChannels));
        if (minimumSupport < 1) {
            throw new IllegalArgumentException("parameter MinimumSupport: " + minimumSupport + " is not >= 1");
        }
        this.minimumSupport = minimumSupport;
        this.comparatorPackages = Set.copyOf(comparatorPackages);
    }

    /** Where progress lines go during {@link #partition}; none by default. */
    public GraphPartitioner onProgress(Consumer<String> progress) {
        this.progress = progress;
        return this;
    }

    /**
     * How many threads the clustering of {@link #partition} uses (the {@code Threads} parameter;
     * default {@link TrajectoryClusterer#defaultThreads()}: every core). The learned state does
     * not depend on it.
     *
     * @throws IllegalArgumentException if {@code threads < 1}
     */
    public GraphPartitioner threads(int threads) {
        if (threads < 1) {
            throw new IllegalArgumentException("parameter Threads: " + threads + " is not >= 1");
        }
        this.threads = threads;
        return this;
    }

    /** The number of threads {@link #partition} clusters on. */
    public int getThreads() {
        return threads > 0 ? threads : TrajectoryClusterer.defaultThreads();
    }

    private ComparatorFactory comparatorFactory() {
        return comparatorPackages.isEmpty() ? ComparatorFactory.getDefault()
                : new ComparatorFactory(GraphPartitioner.class.getClassLoader(), comparatorPackages);
    }

    @Override
    public void partition(ApplicationSpace space) {
        Consumer<String> p = progress != null ? progress : s -> { };
        p.accept("clustering " + space.size() + " TrajectorySets of '" + space.getID() + "' (" + part + ")");
        List<ThresholdClusterer> cs = new TrajectoryClusterer(comparatorFactory(), part, thresholds).onProgress(p)
                .threads(getThreads())
                .cluster(space);
        List<String> ids = List.copyOf(space.getTrajectorySetIDs());
        DependencyGraph g = DependencyGraph.build(cs, ids);
        List<DependencySubGraph> found = g.subGraphs(minimumSupport, actionRelatedChannels);
        p.accept("dependency graph: " + g.clusterers().size() + " Clusterers take part, " + found.size() + " DSGs");
        this.clusterers = List.copyOf(cs);
        this.dsgs = List.copyOf(found);
        this.graph = g;
        this.clustererByKey = null;
        this.provenance = new Provenance(space.getID(), space.size(), Instant.now());
    }

    /** This partitioner with its Clusterers {@link ThresholdClusterer#detached}: no trajectory travels with it. */
    @Override
    public GraphPartitioner detached() {
        return withClusterers(clusterers.stream().map(ThresholdClusterer::detached).toList());
    }

    /**
     * This partitioner with its Clusterers' trajectories taken from {@code space}.
     *
     * @throws IllegalArgumentException where the space lacks a member's trajectory
     */
    @Override
    public GraphPartitioner attach(ApplicationSpace space) {
        if (clusterers.stream().noneMatch(ThresholdClusterer::isDetached)) {
            return this;
        }
        return withClusterers(clusterers.stream().map(c -> c.attach(space)).toList());
    }

    private GraphPartitioner withClusterers(List<ThresholdClusterer> cs) {
        GraphPartitioner g = new GraphPartitioner(part, thresholds, actionRelatedChannels, minimumSupport,
                comparatorPackages);
        g.restore(cs, dsgs, provenance);
        return g;
    }

    /**
     * Sets the learned state directly (for readers): Clusterers and DSGs as stored.
     *
     * @throws IllegalArgumentException if a DSG names a Clusterer or cluster that is not there
     */
    public void restore(List<ThresholdClusterer> clusterers, List<DependencySubGraph> dsgs, Provenance provenance) {
        Map<String, Clusterer> byKey = new HashMap<>();
        for (ThresholdClusterer c : clusterers) {
            if (byKey.put(key(c.getTrajectoryID(), c.getComparatorName()), c) != null) {
                throw new IllegalArgumentException("Clusterer " + c.getTrajectoryID() + " (" + c.getComparatorName()
                        + ") is given twice");
            }
        }
        for (int i = 0; i < dsgs.size(); i++) {
            checkDsg(dsgs.get(i), i, byKey);
        }
        if (provenance != null && (provenance.trajectorySets() < 0 || provenance.applicationSpaceID() == null
                || provenance.created() == null)) {
            throw new IllegalArgumentException("provenance " + provenance + " is incomplete or counts "
                    + provenance.trajectorySets() + " TrajectorySets");
        }
        this.clusterers = List.copyOf(clusterers);
        this.dsgs = List.copyOf(dsgs);
        this.provenance = provenance;
        this.graph = null;
        this.clustererByKey = null;
    }

    /**
     * A stored DSG that breaks a rule of the graph algorithm (see {@link #restore}): which DSG of
     * the list given, for a reader to name the line it came from.
     */
    public static final class DsgFault extends IllegalArgumentException {
        private static final long serialVersionUID = 1L;
        private final int index;

        DsgFault(int index, String message) {
            super(message);
            this.index = index;
        }

        /** The DSG's position in the list given to {@link #restore}. */
        public int index() {
            return index;
        }
    }

    /**
     * Checks what every DSG this partitioner makes satisfies (DESIGN 6): numbered in order, nodes
     * of stored Clusterers and existing clusters, one node per Clusterer, at least two trajectory
     * IDs, one extension shared by all nodes and holding at least MinimumSupport sets, and a node
     * of an action-related channel where such channels are named.
     */
    private void checkDsg(DependencySubGraph d, int index, Map<String, Clusterer> byKey) {
        String what = "DSG " + d.number();
        if (d.number() != index) {
            throw new DsgFault(index, what + " is numbered " + d.number() + " where " + index + " was expected");
        }
        java.util.Set<String> clusterersSeen = new java.util.HashSet<>();
        for (DependencyNode n : d.nodes()) {
            Clusterer c = byKey.get(key(n.trajectoryID(), n.comparatorName()));
            if (c == null || n.clusters().first() < 0 || n.clusters().last() >= c.getNumberOfClusters()) {
                throw new DsgFault(index, what + " names " + n + " but there is no such Clusterer cluster");
            }
            if (!clusterersSeen.add(key(n.trajectoryID(), n.comparatorName()))) {
                throw new DsgFault(index, what + " holds two nodes of Clusterer " + n.clustererLabel()
                        + " (a DSG has one node per Clusterer)");
            }
            java.util.SortedSet<String> ext = new TreeSet<>();
            c.getAssignments().forEach((set, label) -> {
                if (n.clusters().contains(label)) {
                    ext.add(set);
                }
            });
            if (!ext.equals(d.extension())) {
                throw new DsgFault(index, what + ": node " + n + " describes other TrajectorySets than the DSG");
            }
        }
        if (d.trajectoryIDs().size() < 2) {
            throw new DsgFault(index, what + " has nodes of " + d.trajectoryIDs().size()
                    + " trajectory ID only " + d.trajectoryIDs() + " (a DSG links at least two channels)");
        }
        if (d.extension().size() < minimumSupport) {
            throw new DsgFault(index, what + " describes " + d.extension().size()
                    + " TrajectorySets, fewer than MinimumSupport " + minimumSupport);
        }
        if (!actionRelatedChannels.isEmpty()
                && d.trajectoryIDs().stream().noneMatch(actionRelatedChannels::contains)) {
            throw new DsgFault(index, what + " has no node of the ActionRelatedChannels "
                    + actionRelatedChannels);
        }
    }

    private static String key(String id, String comparator) {
        return id + '\u0000' + comparator;
    }

    private Clusterer clusterer(DependencyNode n) {
        Map<String, Clusterer> m = clustererByKey;
        if (m == null) {
            m = new HashMap<>();
            for (Clusterer c : clusterers) {
                m.put(key(c.getTrajectoryID(), c.getComparatorName()), c);
            }
            clustererByKey = m;
        }
        return m.get(key(n.trajectoryID(), n.comparatorName()));
    }

    @Override
    public Part getPart() {
        return part;
    }

    /** The Clusterers of the last partitioning, by trajectory ID and comparator. */
    public List<ThresholdClusterer> getClusterers() {
        return clusterers;
    }

    /** The DSGs of the last partitioning: the partitions. */
    public List<DependencySubGraph> getDependencySubGraphs() {
        return dsgs;
    }

    /**
     * The dependency graph of the last partitioning (for writing it out); rebuilt from the
     * Clusterers where the partitioner was read or received.
     */
    public DependencyGraph getDependencyGraph() {
        if (graph == null) {
            TreeSet<String> ids = new TreeSet<>();
            clusterers.forEach(c -> ids.addAll(c.getAssignments().keySet()));
            graph = DependencyGraph.build(clusterers, List.copyOf(ids));
        }
        return graph;
    }

    public ClusteringThresholds getThresholds() {
        return thresholds;
    }

    public SortedSet<String> getActionRelatedChannels() {
        return actionRelatedChannels;
    }

    public int getMinimumSupport() {
        return minimumSupport;
    }

    public Set<String> getComparatorPackages() {
        return comparatorPackages;
    }

    /** What made the learned state; null before the first partitioning. */
    public Provenance getProvenance() {
        return provenance;
    }

    @Override
    public int getNumberOfPartitions() {
        return dsgs.size();
    }

    @Override
    public Set<String> getMembers(int partition) {
        return dsgs.get(partition).extension();
    }

    @Override
    public Set<String> getRelevantChannels(int partition) {
        return dsgs.get(partition).trajectoryIDs();
    }

    @Override
    public List<Integer> query(TrajectorySet set) {
        double[] f = queryFulfilment(set);
        List<Integer> out = new ArrayList<>();
        for (int i = 0; i < f.length; i++) {
            if (f[i] == 1.0) {
                out.add(i);
            }
        }
        return out;
    }

    @Override
    public double[] queryFulfilment(TrajectorySet set) {
        Map<Clusterer, Integer> cache = new HashMap<>();
        double[] out = new double[dsgs.size()];
        for (int i = 0; i < dsgs.size(); i++) {
            DependencySubGraph d = dsgs.get(i);
            int fulfilled = 0;
            for (DependencyNode n : d.nodes()) {
                Clusterer c = clusterer(n);
                int cluster = cache.computeIfAbsent(c, x -> {
                    GenericTrajectory<?> t = set.trajectory(x.getTrajectoryID());
                    if (t == null) {
                        return Clusterer.UNKNOWN;
                    }
                    // a learned set's own trajectory needs no comparison
                    return x instanceof ThresholdClusterer tc ? tc.cluster(set.getID(), t) : x.cluster(t);
                });
                if (n.clusters().contains(cluster)) {
                    fulfilled++;
                }
            }
            out[i] = d.nodes().isEmpty() ? 0.0 : (double) fulfilled / d.nodes().size();
        }
        return out;
    }

    /** Equal when options, Clusterers and DSGs are equal (provenance is not compared). */
    @Override
    public boolean equals(Object o) {
        return this == o || o instanceof GraphPartitioner g && part == g.part && thresholds.equals(g.thresholds)
                && actionRelatedChannels.equals(g.actionRelatedChannels) && minimumSupport == g.minimumSupport
                && comparatorPackages.equals(g.comparatorPackages) && clusterers.equals(g.clusterers)
                && dsgs.equals(g.dsgs);
    }

    @Override
    public int hashCode() {
        return Objects.hash(part, minimumSupport, dsgs);
    }

    @Override
    public String toString() {
        return "GraphPartitioner[" + part + ", " + clusterers.size() + " Clusterers, " + dsgs.size() + " DSGs]";
    }

    @Serial
    private void readObject(ObjectInputStream in) throws IOException, ClassNotFoundException {
        in.defaultReadObject();
        if (part == null || thresholds == null || clusterers == null || dsgs == null || minimumSupport < 1) {
            throw new java.io.InvalidObjectException("corrupt GraphPartitioner");
        }
        Map<String, Clusterer> byKey = new HashMap<>();
        for (Clusterer c : clusterers) {
            if (c == null || byKey.put(key(c.getTrajectoryID(), c.getComparatorName()), c) != null) {
                throw new java.io.InvalidObjectException("corrupt GraphPartitioner: a Clusterer is missing or twice");
            }
        }
        try {
            for (int i = 0; i < dsgs.size(); i++) {
                checkDsg(dsgs.get(i), i, byKey);
            }
        } catch (IllegalArgumentException | NullPointerException e) {
            throw new java.io.InvalidObjectException("corrupt GraphPartitioner: " + e.getMessage());
        }
    }
}
