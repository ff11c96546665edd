package macs.ofai.learning.modules;

import java.util.Arrays;
import java.util.LinkedHashSet;
import java.util.Set;

import macs.ofai.learning.clustering.ClusteringThresholds;
import macs.ofai.learning.comparison.Comparator;
import macs.ofai.learning.comparison.ComparatorFactory;
import macs.ofai.learning.partitioning.GraphPartitioner;
import macs.ofai.tools.ParameterProvider;
import macs.ofai.tools.ParameterSchema;
import macs.ofai.tools.ParameterSchema.Kind;

/**
 * The config options of the clustering of spec section 5 (DESIGN 5, 6), shared by the
 * PartitioningModule (GraphPartitioner) and the RelevantSensorChannelExtractionModule
 * (GraphChannelExtractor):
 * <ul>
 * <li>{@code MinimumSupport}: the least number of TrajectorySets a DSG must describe (default 2);</li>
 * <li>{@code ActionRelatedChannels}: comma-separated trajectory IDs; DSGs without one are erased
 *     (default: none, keep all);</li>
 * <li>{@code ComparatorPackages}: comma-separated packages whose comparators are used besides
 *     the built-ins;</li>
 * <li>{@code Threshold:<comparator>}: the threshold of every Clusterer using that comparator,
 *     e.g. {@code Threshold:java.lang.Double-Area}, and {@code Threshold:<comparator>:<channel>}
 *     for one channel's, e.g. {@code Threshold:java.lang.Double-Area:IR sensor 6}.</li>
 * </ul>
 *
 * @param thresholds            the thresholds
 * @param minimumSupport        MinimumSupport
 * @param actionRelatedChannels ActionRelatedChannels
 * @param comparatorPackages    ComparatorPackages
 */
record GraphAlgorithmOptions(ClusteringThresholds thresholds, int minimumSupport, Set<String> actionRelatedChannels,
                             Set<String> comparatorPackages) {

    static final String THRESHOLD = "Threshold:";

    /**
     * Adds the options to a module's schema: all of them for a partitioner, MinimumSupport and the
     * thresholds for a channel extractor.
     */
    static ParameterSchema addTo(ParameterSchema schema, boolean forPartitioner) {
        schema.optional("MinimumSupport", Kind.POSITIVE_INT, "least TrajectorySets a DSG must describe (default 2)")
                .optionalPrefix(THRESHOLD, Kind.DOUBLE,
                        "Threshold:<comparator>[:<channel>], the clustering threshold in [0, 1]");
        if (forPartitioner) {
            schema.optional("ActionRelatedChannels", Kind.STRING,
                    "comma-separated trajectory IDs; DSGs without one of them are erased")
                    .optional("ComparatorPackages", Kind.STRING, "comma-separated packages of further comparators");
        }
        return schema;
    }

    /** Whether {@code p} sets any of the options. */
    static boolean given(ParameterProvider p) {
        return p.has("MinimumSupport") || p.has("ComparatorPackages") || p.has("ActionRelatedChannels")
                || p.has("CueMethod") || !ParameterSchema.namesWithPrefix(p, THRESHOLD).isEmpty();
    }

    /** The name of the first option {@code p} sets, for errors. */
    static String firstGiven(ParameterProvider p) {
        for (String n : new String[] {"MinimumSupport", "ComparatorPackages", "ActionRelatedChannels", "CueMethod"}) {
            if (p.has(n)) {
                return n;
            }
        }
        return ParameterSchema.namesWithPrefix(p, THRESHOLD).get(0);
    }

    /**
     * Reads the options.
     *
     * @throws macs.ofai.tools.ParameterException naming the parameter at fault (an unknown
     *         comparator, a threshold outside [0, 1])
     */
    static GraphAlgorithmOptions read(ParameterProvider p) {
        int minimumSupport = p.getInt("MinimumSupport", GraphPartitioner.DEFAULT_MINIMUM_SUPPORT);
        Set<String> actionRelated = list(p, "ActionRelatedChannels");
        Set<String> packages = list(p, "ComparatorPackages");
        ComparatorFactory comparators = packages.isEmpty() ? ComparatorFactory.getDefault()
                : new ComparatorFactory(GraphAlgorithmOptions.class.getClassLoader(), packages);
        ClusteringThresholds thresholds = ClusteringThresholds.defaults();
        for (String name : ParameterSchema.namesWithPrefix(p, THRESHOLD)) {
            String rest = name.substring(THRESHOLD.length());
            int colon = rest.indexOf(':');
            String comparator = colon < 0 ? rest : rest.substring(0, colon);
            String channel = colon < 0 ? null : rest.substring(colon + 1);
            Comparator<?> c = comparators.forName(comparator).orElseThrow(() -> p.error(name,
                    "no comparator named '" + comparator + "' (known: " + comparators.all().keySet() + ")"));
            try {
                if (channel == null) {
                    thresholds.forComparator(c.getName(), p.getDouble(name));
                } else if (channel.isBlank()) {
                    throw p.error(name, "no channel after the comparator");
                } else {
                    thresholds.forChannel(channel, c.getName(), p.getDouble(name));
                }
            } catch (IllegalArgumentException e) {
                throw p.error(name, e.getMessage());
            }
        }
        return new GraphAlgorithmOptions(thresholds, minimumSupport, actionRelated, packages);
    }

    private static Set<String> list(ParameterProvider p, String name) {
        Set<String> out = new LinkedHashSet<>();
        if (p.has(name)) {
            Arrays.stream(p.getString(name).split(",")).map(String::strip).filter(x -> !x.isEmpty()).forEach(out::add);
        }
        return out;
    }
}
