package macs.ofai.learning.modules;

import java.rmi.RemoteException;
import java.util.Set;
import java.util.TreeSet;

import macs.ofai.learning.channelExtraction.ChannelExtractor;
import macs.ofai.learning.channelExtraction.GraphChannelExtractor;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;
import macs.ofai.learning.modules.rmi.RelevantSensorChannelExtractionModuleInterface;
import macs.ofai.learning.partitioning.Partitioner;
import macs.ofai.tools.AdmittedClasses;
import macs.ofai.tools.ParameterProvider;
import macs.ofai.tools.ParameterSchema;
import macs.ofai.tools.ParameterSchema.Kind;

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
 * The GraphChannelExtractor also takes {@code CueMethod}, {@code MinimumSupport} and
 * {@code Threshold:<comparator>[:<channel>]} (see {@link GraphAlgorithmOptions}).
 */
public class RelevantSensorChannelExtractionModule implements RelevantSensorChannelExtractionModuleInterface {

    /** The accepted parameters. */
    public static final ParameterSchema PARAMETERS = GraphAlgorithmOptions.addTo(new ParameterSchema(), false)
            .choice("CueMethod", false, "GraphChannelExtractor, CUE: PREDICTIVE (default) or WITHIN_PARTITION "
                    + "(spec 5.5 to the letter)", "PREDICTIVE", "WITHIN_PARTITION")
            .choice("Type", true, "what the channels are relevant for", "OUTCOME", "CUE")
            .optional("ChannelExtractor", Kind.CLASS_NAME, "the ChannelExtractor class")
            .optional("ChannelExtractorType", Kind.CLASS_NAME, "the same (the spec's prose names it so)")
            .optional("Partitioner", Kind.STRING, "the name of the space's Partitioner to use")
            .rule(p -> {
                if (p.has("ChannelExtractor") == p.has("ChannelExtractorType")) {
                    throw p.error("ChannelExtractor", p.has("ChannelExtractor")
                            ? "give ChannelExtractor or ChannelExtractorType, not both" : "is missing");
                }
            });

    private final String id;
    private final ChannelExtractor.Type type;
    private final Class<? extends ChannelExtractor> extractorClass;
    private final String partitionerName;
    private final ParameterProvider parameters;
    private final String classParameter;
    private final GraphAlgorithmOptions options;
    private final GraphChannelExtractor.CueMethod cueMethod;

    /** @throws macs.ofai.tools.ParameterException naming the parameter at fault */
    public RelevantSensorChannelExtractionModule(ParameterProvider p) {
        PARAMETERS.check(p);
        this.parameters = p;
        this.id = ModuleSupport.moduleID(p, "RelevantSensorChannelExtractionModule");
        this.type = ChannelExtractor.Type.parse(p.getString("Type"), "Type");
        this.classParameter = p.has("ChannelExtractor") ? "ChannelExtractor" : "ChannelExtractorType";
        this.extractorClass = AdmittedClasses.load(p.getString(classParameter), ChannelExtractor.class, p,
                classParameter);
        this.partitionerName = p.getOptionalString("Partitioner").orElse(null);
        if (extractorClass == GraphChannelExtractor.class) {
            options = GraphAlgorithmOptions.read(p);
            cueMethod = p.has("CueMethod") ? GraphChannelExtractor.CueMethod.parse(p.getString("CueMethod"), "CueMethod")
                    : GraphChannelExtractor.CueMethod.PREDICTIVE;
        } else if (GraphAlgorithmOptions.given(p)) {
            throw p.error(GraphAlgorithmOptions.firstGiven(p), "only the GraphChannelExtractor takes this option, not "
                    + extractorClass.getName());
        } else {
            options = null;
            cueMethod = null;
        }
        ChannelExtractor probe = newExtractor();
        if (probe.getType() != type) {
            throw p.error(classParameter, extractorClass.getName() + " extracts " + probe.getType()
                    + " channels and has no (ChannelExtractor.Type) constructor to extract " + type);
        }
    }

    private ChannelExtractor newExtractor() {
        if (options != null) {
            return new GraphChannelExtractor(type, cueMethod, options.thresholds(), options.minimumSupport());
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
        ApplicationSpace space = ModuleSupport.space(appModule, applicationSpaceID);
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
