package macs.ofai.learning.modules;

import java.rmi.RemoteException;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;

import macs.ofai.learning.channelExtraction.ChannelExtractor;
import macs.ofai.learning.channelExtraction.GraphChannelExtractor;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;
import macs.ofai.learning.modules.rmi.RelevantSensorChannelExtractionModuleInterface;
import macs.ofai.learning.parameters.Parameter;
import macs.ofai.learning.parameters.ParameterGroup;
import macs.ofai.learning.partitioning.Partitioner;
import macs.ofai.tools.AdmittedClasses;
import macs.ofai.tools.ModuleParameter;
import macs.ofai.tools.ParameterProvider;
import macs.ofai.tools.ParameterSchema;

/**
 * The Relevant Sensor Channel Extraction Module (spec 3.3.4): creates a ChannelExtractor of the
 * configured class for the partitions of an ApplicationSpace and stores it back under this
 * module's ID.
 *
 * <p>Parameters: {@code Type} (OUTCOME or CUE), {@code ChannelExtractor} (the class, e.g.
 * {@code macs.ofai.learning.channelExtraction.GraphChannelExtractor}; the spec's prose also calls
 * it {@code ChannelExtractorType}, accepted as well; created through its
 * {@code (ChannelExtractor.Type)} constructor or its no-argument one), and optionally
 * {@code Partitioner} (the name of the Partitioner in the space to use; default: the only one).
 * The GraphChannelExtractor also takes {@code CueMethod}, {@code IgnoredCueChannels}, {@code MinimumSupport} and
 * {@code Threshold:<comparator>[:<channel>]} (see {@link GraphAlgorithmOptions}).
 */
public class RelevantSensorChannelExtractionModule implements RelevantSensorChannelExtractionModuleInterface {

    /** {@code Type}: what the channels are relevant for. */
    public static final Parameter<ChannelExtractor.Type> TYPE = Parameter.choice("Type", ChannelExtractor.Type.class)
            .required().description("what the channels are relevant for");
    /** {@code ChannelExtractor}: the ChannelExtractor class. */
    public static final Parameter<Class<? extends ChannelExtractor>> CHANNEL_EXTRACTOR = ModuleParameter
            .className("ChannelExtractor", ChannelExtractor.class).absentMeans("ChannelExtractorType")
            .description("the ChannelExtractor class");
    /** {@code ChannelExtractorType}: the same, as the spec's prose names it. */
    public static final Parameter<Class<? extends ChannelExtractor>> CHANNEL_EXTRACTOR_TYPE = ModuleParameter
            .className("ChannelExtractorType", ChannelExtractor.class).absentMeans("ChannelExtractor")
            .description("the same as ChannelExtractor (the spec's prose names it so); give one of the two");
    /** {@code Partitioner}: the name of the space's Partitioner to use. */
    public static final Parameter<String> PARTITIONER = Parameter.string("Partitioner")
            .absentMeans("the space's only one").description("the name of the space's Partitioner to use");
    /** {@code CueMethod}: how the GraphChannelExtractor finds CUE channels. */
    public static final Parameter<GraphChannelExtractor.CueMethod> CUE_METHOD = Parameter
            .choice("CueMethod", GraphChannelExtractor.CueMethod.class).withDefault(GraphChannelExtractor.CueMethod.DISCRIMINATIVE)
            .description("CUE channels: DISCRIMINATIVE, PREDICTIVE, or WITHIN_PARTITION (spec 5.5 to the letter)");
    /** {@code IgnoredCueChannels}: trajectory IDs never taken for cues (DISCRIMINATIVE). */
    public static final Parameter<List<String>> IGNORED_CUE_CHANNELS = Parameter.list("IgnoredCueChannels")
            .absentMeans("none").description("trajectory IDs never taken for cue channels (CueMethod DISCRIMINATIVE), "
                    + "e.g. the odometry pose, which says nothing of what lies ahead");

    /** The options of the GraphChannelExtractor. */
    static final ParameterGroup GRAPH_OPTIONS = new ParameterGroup("GraphChannelExtractor",
            List.of(CUE_METHOD, IGNORED_CUE_CHANNELS, GraphAlgorithmOptions.MINIMUM_SUPPORT), List.of(GraphAlgorithmOptions.THRESHOLD));

    /** The accepted parameters. */
    public static final ParameterSchema PARAMETERS = ParameterSchema.of("RelevantSensorChannelExtractionModule", TYPE,
            CHANNEL_EXTRACTOR, CHANNEL_EXTRACTOR_TYPE, PARTITIONER).with(GRAPH_OPTIONS)
            .rule(p -> {
                if (CHANNEL_EXTRACTOR.isGiven(p) == CHANNEL_EXTRACTOR_TYPE.isGiven(p)) {
                    throw p.error(CHANNEL_EXTRACTOR.name(), CHANNEL_EXTRACTOR.isGiven(p)
                            ? "give ChannelExtractor or ChannelExtractorType, not both" : "is missing");
                }
            });

    private final String id;
    /** The copies of the spaces learned on, brought up to date each round (DESIGN 9). */
    private final ModuleSupport.Replicas replicas = new ModuleSupport.Replicas();
    private final ChannelExtractor.Type type;
    private final Class<? extends ChannelExtractor> extractorClass;
    private final String partitionerName;
    private final ParameterProvider parameters;
    private final String classParameter;
    private final GraphAlgorithmOptions options;
    private final GraphChannelExtractor.CueMethod cueMethod;
    private final Set<String> ignoredCueChannels;

    /** @throws macs.ofai.tools.ParameterException naming the parameter at fault */
    public RelevantSensorChannelExtractionModule(ParameterProvider p) {
        PARAMETERS.check(p);
        this.parameters = p;
        this.id = ModuleSupport.moduleID(p, "RelevantSensorChannelExtractionModule");
        this.type = TYPE.get(p);
        Parameter<Class<? extends ChannelExtractor>> classParam = CHANNEL_EXTRACTOR.isGiven(p) ? CHANNEL_EXTRACTOR
                : CHANNEL_EXTRACTOR_TYPE;
        this.classParameter = classParam.name();
        this.extractorClass = classParam.get(p);
        this.partitionerName = PARTITIONER.get(p);
        if (extractorClass == GraphChannelExtractor.class) {
            options = GraphAlgorithmOptions.read(p);
            cueMethod = CUE_METHOD.get(p);
            ignoredCueChannels = new TreeSet<>(IGNORED_CUE_CHANNELS.find(p).orElse(List.of()));
        } else if (GRAPH_OPTIONS.firstGiven(p).isPresent()) {
            throw p.error(GRAPH_OPTIONS.firstGiven(p).get(), "only the GraphChannelExtractor takes this option, not "
                    + extractorClass.getName());
        } else {
            options = null;
            cueMethod = null;
            ignoredCueChannels = Set.of();
        }
        ChannelExtractor probe = newExtractor();
        if (probe.getType() != type) {
            throw p.error(classParameter, extractorClass.getName() + " extracts " + probe.getType()
                    + " channels and has no (ChannelExtractor.Type) constructor to extract " + type);
        }
    }

    private ChannelExtractor newExtractor() {
        if (options != null) {
            return new GraphChannelExtractor(type, cueMethod, options.thresholds(), options.minimumSupport(),
                    ignoredCueChannels);
        }
        return AdmittedClasses.instantiate(extractorClass, ChannelExtractor.Type.class, type, parameters,
                classParameter);
    }

    @Override
    public String getID() {
        return id;
    }

    @Override
    public ChannelExtractor.Type getType() {
        return type;
    }

    @Override
    public ChannelExtractor extractRelevantSensorChannels(ApplicationSpacesModuleInterface appModule,
            String applicationSpaceID, String partitionerName) throws RemoteException {
        ApplicationSpace space = replicas.space(appModule, applicationSpaceID);
        String name = ModuleSupport.partitionerName(space, partitionerName);
        Partitioner partitioner = space.getPartitioner(name);
        ChannelExtractor e = newExtractor();
        e.extract(space, partitioner);
        appModule.addChannelExtractor(applicationSpaceID, id, e);
        return e;
    }

    @Override
    public Set<String> extractRelevantSensorChannels(ApplicationSpacesModuleInterface appModule,
            String applicationSpaceID, int part) throws RemoteException {
        ChannelExtractor e = extractRelevantSensorChannels(appModule, applicationSpaceID, partitionerName);
        if (part < 0 || part >= e.getNumberOfPartitions()) {
            return Set.of();
        }
        return new TreeSet<>(e.getRelevantChannels(part));
    }

    /** The configured Partitioner name, or null for "the only one". */
    public String getPartitionerName() {
        return partitionerName;
    }
}
