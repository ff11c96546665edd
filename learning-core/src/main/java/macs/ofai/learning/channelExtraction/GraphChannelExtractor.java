package macs.ofai.learning.channelExtraction;

import java.io.Serial;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Objects;
import java.util.Set;
import java.util.SortedSet;
import java.util.TreeSet;

import macs.ofai.learning.clustering.ClusteringThresholds;
import macs.ofai.learning.clustering.ThresholdClusterer;
import macs.ofai.learning.clustering.TrajectoryClusterer;
import macs.ofai.learning.comparison.ComparatorFactory;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.partitioning.DependencySubGraph;
import macs.ofai.learning.partitioning.GraphPartitioner;
import macs.ofai.learning.partitioning.Partitioner;

/**
 * Relevant sensor channels from the clustering of spec section 5 (spec 5.5).
 *
 * <p>{@link Type#OUTCOME}: the partitioning already extracted them — the trajectory IDs of each
 * partition's nodes (for a GraphPartitioner, its DSG's nodes; spec figure 5 gives "Channel A" and
 * "Index Channel" for the demo).
 *
 * <p>{@link Type#CUE}, three methods:
 * <ul>
 * <li>{@link CueMethod#DISCRIMINATIVE} (the default, DESIGN 13): the channels whose pre-application
 *     views tell the partition's TrajectorySets from all others, chosen greedily by a
 *     leave-one-out nearest-neighbour score ({@link DiscriminativeCueSelection}); channels named in
 *     {@code ignoredChannels} are never cues (the pose relative to where the driver started, say,
 *     which says nothing of what lies ahead);</li>
 * <li>{@link CueMethod#WITHIN_PARTITION}, spec 5.5 to the letter: the clustering limited to the
 *     TrajectorySets of one partition and to the pre-application part; the cue channels of the
 *     partition are the trajectory IDs of the DSGs found there (channels whose pre-application
 *     phase varies coherently inside the partition);</li>
 * <li>{@link CueMethod#PREDICTIVE}: the pre-application phase of every TrajectorySet
 *     is clustered, and a channel is a cue of partition p iff some union of its pre-application
 *     clusters, each of at least MinimumSupport sets, contains exactly p's TrajectorySets — the node
 *     it would add to p's DSG, had the
 *     clustering been on the pre-application part. These channels tell p's sets from all others
 *     before the behaviour is applied: they predict the outcome. The spec's literal reading cannot
 *     find a channel that is the same in every set of a partition (one cluster takes no part), which
 *     is exactly the cue a robot needs. Single linkage chains continuous views together, though, so
 *     that on a robot's noisy or graded views few partitions get a cue: hence DISCRIMINATIVE.</li>
 * </ul>
 */
public final class GraphChannelExtractor implements ChannelExtractor {
    @Serial
    private static final long serialVersionUID = 3L;

    /** How cue channels are found; see the class comment. */
    public enum CueMethod {
        /** Channels whose pre-application views tell the partition's sets from the others (nearest neighbour). */
        DISCRIMINATIVE,
        /** Channels whose pre-application clusters single out the partition's sets. */
        PREDICTIVE,
        /** Spec 5.5 literally: DSGs of the pre-application part inside the partition. */
        WITHIN_PARTITION;

        /** Parses a config value, naming the parameter in the error. */
        public static CueMethod parse(String value, String parameter) {
            String v = value == null ? "" : value.strip();
            for (CueMethod m : values()) {
                if (m.name().equalsIgnoreCase(v)) {
                    return m;
                }
            }
            throw new IllegalArgumentException("parameter " + parameter + ": '" + v
                    + "' is not DISCRIMINATIVE, PREDICTIVE or WITHIN_PARTITION");
        }
    }

    private final Type type;
    private final CueMethod cueMethod;
    private final ClusteringThresholds thresholds;
    private final int minimumSupport;
    private final SortedSet<String> ignoredChannels;
    private List<SortedSet<String>> channels = List.of();
    /** Per partition, the score its DISCRIMINATIVE cue channels reached; empty for the other methods. */
    private double[] separation = new double[0];

    /** An extractor of {@code type} with the default options. */
    public GraphChannelExtractor(Type type) {
        this(type, CueMethod.DISCRIMINATIVE, ClusteringThresholds.defaults(), GraphPartitioner.DEFAULT_MINIMUM_SUPPORT);
    }

    /** OUTCOME, the spec's example configuration. */
    public GraphChannelExtractor() {
        this(Type.OUTCOME);
    }

    public GraphChannelExtractor(Type type, CueMethod cueMethod, ClusteringThresholds thresholds, int minimumSupport) {
        this(type, cueMethod, thresholds, minimumSupport, Set.of());
    }

    /**
     * An extractor whose CUE channels (DISCRIMINATIVE) are never any of {@code ignoredChannels}.
     *
     * @throws IllegalArgumentException for a MinimumSupport below 1
     */
    public GraphChannelExtractor(Type type, CueMethod cueMethod, ClusteringThresholds thresholds, int minimumSupport,
            Set<String> ignoredChannels) {
        this.ignoredChannels = Collections.unmodifiableSortedSet(new TreeSet<>(ignoredChannels));
        this.type = Objects.requireNonNull(type);
        this.cueMethod = Objects.requireNonNull(cueMethod);
        this.thresholds = Objects.requireNonNull(thresholds);
        if (minimumSupport < 1) {
            throw new IllegalArgumentException("parameter MinimumSupport: " + minimumSupport + " is not >= 1");
        }
        this.minimumSupport = minimumSupport;
    }

    @Override
    public Type getType() {
        return type;
    }

    public CueMethod getCueMethod() {
        return cueMethod;
    }

    public ClusteringThresholds getThresholds() {
        return thresholds;
    }

    public int getMinimumSupport() {
        return minimumSupport;
    }

    /** The channels never taken for cues (DISCRIMINATIVE), in ID order. */
    public SortedSet<String> getIgnoredChannels() {
        return ignoredChannels;
    }

    /**
     * How well partition {@code partition}'s DISCRIMINATIVE cue channels tell its sets from the
     * others (balanced accuracy, leave one out: 0.5 chance, 1 perfect), NaN where nothing was scored
     * (another method, too few members).
     */
    public double getSeparation(int partition) {
        return partition < separation.length ? separation[partition] : Double.NaN;
    }

    @Override
    public void extract(ApplicationSpace space, Partitioner partitioner) {
        int n = partitioner.getNumberOfPartitions();
        List<SortedSet<String>> out = new ArrayList<>(n);
        double[] scores = new double[0];
        if (type == Type.OUTCOME) {
            for (int p = 0; p < n; p++) {
                out.add(frozen(partitioner.getRelevantChannels(p)));
            }
        } else if (cueMethod == CueMethod.DISCRIMINATIVE) {
            DiscriminativeCueSelection.Result r = DiscriminativeCueSelection.select(space, partitioner, ignoredChannels,
                    minimumSupport);
            out.addAll(r.channels());
            scores = r.separation();
        } else if (cueMethod == CueMethod.PREDICTIVE) {
            List<ThresholdClusterer> pre = new TrajectoryClusterer(ComparatorFactory.getDefault(), Part.PRE, thresholds)
                    .cluster(space);
            for (int p = 0; p < n; p++) {
                Set<String> members = partitioner.getMembers(p);
                TreeSet<String> cues = new TreeSet<>();
                for (ThresholdClusterer c : pre) {
                    if (c.getNumberOfClusters() > 1 && singlesOut(c, members, minimumSupport)) {
                        cues.add(c.getTrajectoryID());
                    }
                }
                out.add(Collections.unmodifiableSortedSet(cues));
            }
        } else {
            for (int p = 0; p < n; p++) {
                ApplicationSpace sub = new ApplicationSpace(space.getID());
                for (String id : partitioner.getMembers(p)) {
                    TrajectorySet s = space.getTrajectorySet(id);
                    if (s != null) {
                        sub.addTrajectorySet(s);
                    }
                }
                GraphPartitioner g = new GraphPartitioner(Part.PRE, thresholds, Set.of(), minimumSupport, Set.of());
                g.partition(sub);
                TreeSet<String> cues = new TreeSet<>();
                for (DependencySubGraph d : g.getDependencySubGraphs()) {
                    cues.addAll(d.trajectoryIDs());
                }
                out.add(Collections.unmodifiableSortedSet(cues));
            }
        }
        channels = List.copyOf(out);
        separation = scores;
    }

    /**
     * Whether some union of {@code c}'s clusters, each of at least {@code support} sets, holds
     * exactly the sets {@code members}. (Without the support, a channel of pure noise — every set
     * a cluster of its own — would single out any partition.)
     */
    private static boolean singlesOut(ThresholdClusterer c, Set<String> members, int support) {
        if (members.isEmpty()) {
            return false;
        }
        Set<Integer> inside = new TreeSet<>();
        for (String m : members) {
            int l = c.clusterOf(m);
            if (l < 0) {
                return false;
            }
            inside.add(l);
        }
        int[] size = new int[c.getNumberOfClusters()];
        for (int l : c.getAssignments().values()) {
            size[l]++;
        }
        int covered = 0;
        for (int l : inside) {
            if (size[l] < support) {
                return false;
            }
            covered += size[l];
        }
        return covered == members.size();
    }

    private static SortedSet<String> frozen(Set<String> s) {
        return Collections.unmodifiableSortedSet(new TreeSet<>(s));
    }

    /** Sets the extracted channels directly (for readers). */
    public void restore(List<? extends Set<String>> channelsByPartition) {
        restore(channelsByPartition, new double[0]);
    }

    /**
     * Sets the extracted channels and their separation scores directly (for readers).
     *
     * @throws IllegalArgumentException where there are scores, but not one per partition
     */
    public void restore(List<? extends Set<String>> channelsByPartition, double[] separationByPartition) {
        if (separationByPartition.length != 0 && separationByPartition.length != channelsByPartition.size()) {
            throw new IllegalArgumentException(separationByPartition.length + " separation scores for "
                    + channelsByPartition.size() + " partitions");
        }
        List<SortedSet<String>> out = new ArrayList<>();
        channelsByPartition.forEach(s -> out.add(frozen(s)));
        channels = List.copyOf(out);
        separation = separationByPartition.clone();
    }

    @Override
    public int getNumberOfPartitions() {
        return channels.size();
    }

    @Override
    public Set<String> getRelevantChannels(int partition) {
        return channels.get(partition);
    }

    /** The union of the relevant channels of every partition. */
    public SortedSet<String> getAllRelevantChannels() {
        TreeSet<String> all = new TreeSet<>();
        channels.forEach(all::addAll);
        return Collections.unmodifiableSortedSet(all);
    }

    @Override
    public boolean equals(Object o) {
        return this == o || o instanceof GraphChannelExtractor g && type == g.type && cueMethod == g.cueMethod
                && thresholds.equals(g.thresholds) && minimumSupport == g.minimumSupport && channels.equals(g.channels)
                && ignoredChannels.equals(g.ignoredChannels) && java.util.Arrays.equals(separation, g.separation);
    }

    @Override
    public int hashCode() {
        return Objects.hash(type, cueMethod, channels);
    }

    @Override
    public String toString() {
        return "GraphChannelExtractor[" + type + (type == Type.CUE ? " " + cueMethod : "") + ", " + channels + "]";
    }
}
