package macs.ofai.learning.modules;

import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

import macs.ofai.learning.clustering.ClusteringThresholds;
import macs.ofai.learning.comparison.Comparator;
import macs.ofai.learning.comparison.ComparatorFactory;
import macs.ofai.learning.parameters.Parameter;
import macs.ofai.learning.parameters.ParameterFamily;
import macs.ofai.learning.parameters.ParameterGroup;
import macs.ofai.learning.parameters.ParameterType;
import macs.ofai.learning.partitioning.GraphPartitioner;
import macs.ofai.tools.ParameterProvider;

/**
 * The config options of the clustering of spec section 5 (DESIGN 5, 6), shared by the
 * PartitioningModule (GraphPartitioner) and the RelevantSensorChannelExtractionModule
 * (GraphChannelExtractor); each is declared once below.
 *
 * @param thresholds            the thresholds ({@link #THRESHOLD})
 * @param minimumSupport        {@link #MINIMUM_SUPPORT}
 * @param actionRelatedChannels {@link #ACTION_RELATED_CHANNELS}
 * @param comparatorPackages    {@link #COMPARATOR_PACKAGES}
 */
record GraphAlgorithmOptions(ClusteringThresholds thresholds, int minimumSupport, Set<String> actionRelatedChannels,
                             Set<String> comparatorPackages) {

    /** {@code MinimumSupport}: the least number of TrajectorySets a DSG must describe. */
    static final Parameter<Integer> MINIMUM_SUPPORT = Parameter.integer("MinimumSupport", 1, Integer.MAX_VALUE)
            .withDefault(GraphPartitioner.DEFAULT_MINIMUM_SUPPORT)
            .description("the least number of TrajectorySets a DSG must describe");
    /** {@code ActionRelatedChannels}: DSGs without one of these trajectory IDs are erased. */
    static final Parameter<List<String>> ACTION_RELATED_CHANNELS = Parameter.list("ActionRelatedChannels")
            .absentMeans("none: keep every DSG").description("trajectory IDs; DSGs without one of them are erased");
    /** {@code ComparatorPackages}: packages whose comparators are used besides the built-ins. */
    static final Parameter<List<String>> COMPARATOR_PACKAGES = Parameter.list("ComparatorPackages")
            .absentMeans("the built-ins only").description("packages of further comparators");
    /**
     * {@code Threshold:<comparator>} (every Clusterer using that comparator) and
     * {@code Threshold:<comparator>:<channel>} (one channel's), e.g.
     * {@code Threshold:java.lang.Double-Area:IR sensor 6}.
     */
    static final ParameterFamily<Double> THRESHOLD = ParameterFamily.of("Threshold:", "Threshold:<comparator>[:<channel>]",
            ParameterType.decimal()).within(v -> v >= 0 && v <= 1, "[0, 1]")
            .description("the clustering threshold of a comparator (of one channel)");

    /** The options of the GraphPartitioner. */
    static final ParameterGroup PARTITIONER = new ParameterGroup("GraphPartitioner",
            List.of(MINIMUM_SUPPORT, ACTION_RELATED_CHANNELS, COMPARATOR_PACKAGES), List.of(THRESHOLD));

    /**
     * Reads the options.
     *
     * @throws macs.ofai.tools.ParameterException naming the parameter at fault (an unknown
     *         comparator, a threshold outside [0, 1])
     */
    static GraphAlgorithmOptions read(ParameterProvider p) {
        int minimumSupport = MINIMUM_SUPPORT.get(p);
        Set<String> actionRelated = new LinkedHashSet<>(ACTION_RELATED_CHANNELS.find(p).orElse(List.of()));
        Set<String> packages = new LinkedHashSet<>(COMPARATOR_PACKAGES.find(p).orElse(List.of()));
        ComparatorFactory comparators = packages.isEmpty() ? ComparatorFactory.getDefault()
                : new ComparatorFactory(GraphAlgorithmOptions.class.getClassLoader(), packages);
        ClusteringThresholds thresholds = ClusteringThresholds.defaults();
        for (Map.Entry<String, Double> e : THRESHOLD.read(p).entrySet()) {
            String name = THRESHOLD.prefix() + e.getKey();
            String rest = e.getKey();
            int colon = rest.indexOf(':');
            String comparator = colon < 0 ? rest : rest.substring(0, colon);
            String channel = colon < 0 ? null : rest.substring(colon + 1);
            Comparator<?> c = comparators.forName(comparator).orElseThrow(() -> p.error(name,
                    "no comparator named '" + comparator + "' (known: " + comparators.all().keySet() + ")"));
            try {
                if (channel == null) {
                    thresholds.forComparator(c.getName(), e.getValue());
                } else if (channel.isBlank()) {
                    throw p.error(name, "no channel after the comparator");
                } else {
                    thresholds.forChannel(channel, c.getName(), e.getValue());
                }
            } catch (IllegalArgumentException x) {
                throw p.error(name, x.getMessage());
            }
        }
        return new GraphAlgorithmOptions(thresholds, minimumSupport, actionRelated, packages);
    }
}
