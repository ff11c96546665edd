package macs.ofai.learning.modules;

import java.rmi.RemoteException;

import macs.ofai.learning.channelExtraction.ChannelExtractor;
import macs.ofai.learning.characterisation.EventCharacteriser;
import macs.ofai.learning.characterisation.NeuralNetworkEventCharacteriser;
import macs.ofai.learning.characterisation.PrototypeEventCharacteriser;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;
import macs.ofai.learning.modules.rmi.EventCharacterisationModuleInterface;
import macs.ofai.tools.AdmittedClasses;
import macs.ofai.tools.ParameterProvider;
import macs.ofai.tools.ParameterSchema;
import macs.ofai.tools.ParameterSchema.Kind;

/**
 * The Event Characterisation Module (spec 3.1): creates EventCharacterisers of the configured
 * class that describe the cue and outcome events of each partition of an ApplicationSpace on the
 * relevant channels a ChannelExtractor found, and stores them back in the space.
 *
 * <p>Parameter {@code EventCharacteriser}: the class (default
 * {@code macs.ofai.learning.characterisation.PrototypeEventCharacteriser}, trajectory prototypes;
 * {@code macs.ofai.learning.characterisation.NeuralNetworkEventCharacteriser} is the other one the
 * project has). The two project characterisers take their settings from the config too:
 * {@code Resolution} (points on the relative time axis, both); for the neural network
 * {@code HiddenUnits}, {@code Epochs}, {@code BatchSize}, {@code LearningRate}, {@code Momentum},
 * {@code WeightDecay}, {@code TargetLoss}, {@code TestFraction}, {@code Seed} and
 * {@code CueChannels} (see {@link NeuralNetworkEventCharacteriser.Settings}). Another class is
 * created through its no-argument constructor.
 */
public class EventCharacterisationModule implements EventCharacterisationModuleInterface {

    /** The default characteriser class. */
    public static final String DEFAULT_CHARACTERISER = "macs.ofai.learning.characterisation.PrototypeEventCharacteriser";

    /** The accepted parameters. */
    public static final ParameterSchema PARAMETERS = new ParameterSchema()
            .optional("EventCharacteriser", Kind.CLASS_NAME, "the EventCharacteriser class")
            .optional("Resolution", Kind.POSITIVE_INT, "points of the relative time axis")
            .optional("HiddenUnits", Kind.POSITIVE_INT, "neural network: hidden units")
            .optional("Epochs", Kind.POSITIVE_INT, "neural network: most training epochs")
            .optional("BatchSize", Kind.POSITIVE_INT, "neural network: mini-batch size")
            .optional("LearningRate", Kind.POSITIVE_DOUBLE, "neural network: learning rate")
            .optional("Momentum", Kind.DOUBLE, "neural network: momentum")
            .optional("WeightDecay", Kind.DOUBLE, "neural network: L2 weight decay")
            .optional("TargetLoss", Kind.DOUBLE, "neural network: training stops below this loss")
            .optional("TestFraction", Kind.DOUBLE, "neural network: fraction of sets held out")
            .optional("Seed", Kind.LONG, "neural network: random seed")
            .optional("CueChannels", Kind.STRING, "neural network: the cue channels (comma-separated)");

    private final String id;
    private final Class<? extends EventCharacteriser> characteriserClass;
    private final ParameterProvider parameters;

    /** @throws macs.ofai.tools.ParameterException naming the parameter at fault */
    public EventCharacterisationModule(ParameterProvider p) {
        PARAMETERS.check(p);
        this.parameters = p;
        this.id = ModuleSupport.moduleID(p, "EventCharacteriserModule");
        this.characteriserClass = AdmittedClasses.load(p.getString("EventCharacteriser", DEFAULT_CHARACTERISER),
                EventCharacteriser.class, p, "EventCharacteriser");
        newCharacteriser();
    }

    private EventCharacteriser newCharacteriser() {
        java.util.function.Function<String, String> setting = name -> parameters.getString(name, null);
        try {
            if (characteriserClass == PrototypeEventCharacteriser.class) {
                return PrototypeEventCharacteriser.fromParameters(setting);
            }
            if (characteriserClass == NeuralNetworkEventCharacteriser.class) {
                return new NeuralNetworkEventCharacteriser(NeuralNetworkEventCharacteriser.Settings.parse(setting));
            }
        } catch (IllegalArgumentException e) {
            throw parameters.error("EventCharacteriser", e.getMessage(), e);
        }
        return AdmittedClasses.instantiate(characteriserClass, null, null, parameters, "EventCharacteriser");
    }

    @Override
    public String getID() {
        return id;
    }

    @Override
    public String characteriserName(String channelExtractorName) {
        return id + "-" + channelExtractorName;
    }

    @Override
    public EventCharacteriser characteriseEvents(ApplicationSpacesModuleInterface appModule,
            String applicationSpaceID, String partitionerName, String channelExtractorName) throws RemoteException {
        ApplicationSpace space = ModuleSupport.space(appModule, applicationSpaceID);
        String pName = ModuleSupport.partitionerName(space, partitionerName);
        ChannelExtractor channels = space.getChannelExtractor(channelExtractorName);
        if (channels == null) {
            throw new IllegalArgumentException("ApplicationSpace '" + applicationSpaceID + "' has no ChannelExtractor '"
                    + channelExtractorName + "' (it has " + space.getChannelExtractors().keySet() + ")");
        }
        EventCharacteriser c = newCharacteriser();
        c.characterise(space, space.getPartitioner(pName), channels);
        appModule.addEventCharacteriser(applicationSpaceID, characteriserName(channelExtractorName), c);
        return c;
    }
}
