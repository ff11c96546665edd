package macs.ofai.learning.modules;

import java.rmi.RemoteException;
import java.util.Map;
import java.util.Optional;

import macs.ofai.learning.channelExtraction.ChannelExtractor;
import macs.ofai.learning.characterisation.EventCharacteriser;
import macs.ofai.learning.characterisation.NeuralNetworkEventCharacteriser;
import macs.ofai.learning.characterisation.NeuralNetworkSettings;
import macs.ofai.learning.characterisation.PrototypeEventCharacteriser;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;
import macs.ofai.learning.modules.rmi.EventCharacterisationModuleInterface;
import macs.ofai.learning.parameters.Parameter;
import macs.ofai.learning.parameters.ParameterGroup;
import macs.ofai.tools.AdmittedClasses;
import macs.ofai.tools.ModuleParameter;
import macs.ofai.tools.ParameterProvider;
import macs.ofai.tools.ParameterSchema;

/**
 * The Event Characterisation Module (spec 3.1): creates EventCharacterisers of the configured
 * class that describe the cue and outcome events of each partition of an ApplicationSpace on the
 * relevant channels a ChannelExtractor found, and stores them back in the space.
 *
 * <p>Parameter {@code EventCharacteriser}: the class (default
 * {@code macs.ofai.learning.characterisation.PrototypeEventCharacteriser}, trajectory prototypes;
 * {@code macs.ofai.learning.characterisation.NeuralNetworkEventCharacteriser} is the other one the
 * project has). The two project characterisers take their settings from the config too
 * ({@link PrototypeEventCharacteriser#PARAMETERS}, {@link NeuralNetworkSettings#PARAMETERS}); a
 * setting of the other one is an error. Another class is
 * created through its no-argument constructor.
 */
public class EventCharacterisationModule implements EventCharacterisationModuleInterface {

    /** {@code EventCharacteriser}: the EventCharacteriser class. */
    public static final Parameter<Class<? extends EventCharacteriser>> EVENT_CHARACTERISER = ModuleParameter
            .className("EventCharacteriser", EventCharacteriser.class).withDefault(PrototypeEventCharacteriser.class)
            .description("the EventCharacteriser class");

    /** The accepted parameters: the module's, and those of the two project characterisers. */
    public static final ParameterSchema PARAMETERS = ParameterSchema.of("EventCharacterisationModule",
            EVENT_CHARACTERISER).with(PrototypeEventCharacteriser.PARAMETERS).with(NeuralNetworkSettings.PARAMETERS)
            .rule(EventCharacterisationModule::onlyTheChosenCharacterisersSettings);

    /** The settings each project characteriser takes. */
    private static final Map<Class<?>, ParameterGroup> SETTINGS = Map.of(
            PrototypeEventCharacteriser.class, PrototypeEventCharacteriser.PARAMETERS,
            NeuralNetworkEventCharacteriser.class, NeuralNetworkSettings.PARAMETERS);

    private static void onlyTheChosenCharacterisersSettings(ParameterProvider p) {
        Class<?> chosen = EVENT_CHARACTERISER.get(p);
        ParameterGroup own = SETTINGS.get(chosen);
        for (ParameterGroup g : SETTINGS.values()) {
            Optional<String> given = g.firstGiven(p).filter(n -> own == null || !own.declares(n));
            if (given.isPresent()) {
                throw p.error(given.get(), "only the " + g.title() + " takes this setting, not " + chosen.getName());
            }
        }
    }

    private final String id;
    /** The copies of the spaces learned on, brought up to date each round (DESIGN 9). */
    private final ModuleSupport.Replicas replicas = new ModuleSupport.Replicas();
    private final Class<? extends EventCharacteriser> characteriserClass;
    private final ParameterProvider parameters;

    /** @throws macs.ofai.tools.ParameterException naming the parameter at fault */
    public EventCharacterisationModule(ParameterProvider p) {
        PARAMETERS.check(p);
        this.parameters = p;
        this.id = ModuleSupport.moduleID(p, "EventCharacteriserModule");
        this.characteriserClass = EVENT_CHARACTERISER.get(p);
        newCharacteriser();
    }

    private EventCharacteriser newCharacteriser() {
        if (characteriserClass == PrototypeEventCharacteriser.class) {
            return PrototypeEventCharacteriser.from(parameters);
        }
        if (characteriserClass == NeuralNetworkEventCharacteriser.class) {
            return new NeuralNetworkEventCharacteriser(NeuralNetworkSettings.from(parameters));
        }
        return AdmittedClasses.instantiate(characteriserClass, null, null, parameters, EVENT_CHARACTERISER.name());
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
        ApplicationSpace space = replicas.space(appModule, applicationSpaceID);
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
