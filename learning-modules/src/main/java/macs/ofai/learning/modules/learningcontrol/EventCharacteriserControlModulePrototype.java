package macs.ofai.learning.modules.learningcontrol;

import java.rmi.NotBoundException;
import java.rmi.RemoteException;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;
import java.util.concurrent.ConcurrentHashMap;

import macs.ofai.learning.characterisation.EventCharacteriser;
import macs.ofai.learning.characterisation.NeuralNetworkEventCharacteriser;
import macs.ofai.learning.modules.management.RmiEndpoints;
import macs.ofai.learning.modules.rmi.ApplicationSpaceStatus;
import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;
import macs.ofai.learning.modules.rmi.EventCharacterisationModuleInterface;
import macs.ofai.learning.modules.rmi.EventCharacteriserControlModule;
import macs.ofai.learning.parameters.Parameter;
import macs.ofai.tools.ParameterProvider;
import macs.ofai.tools.ParameterSchema;

/**
 * Characterises the events of a space whenever one of its ChannelExtractors changed (spec 3.1):
 * every {@code UpdateInterval} seconds it compares each ChannelExtractor's revision with the one
 * last characterised and where it grew invokes
 * {@link EventCharacterisationModuleInterface#characteriseEvents} of the module at
 * {@code EventCharacterisationModuleInterface}, with the Partitioner named by {@code Partitioner}
 * (default: the space's only one).
 */
public final class EventCharacteriserControlModulePrototype extends PollingControlModule
        implements EventCharacteriserControlModule {

    /** The accepted parameters. */
    /** {@code EventCharacterisationModuleInterface}: the EventCharacterisationModule to invoke. */
    public static final Parameter<RmiEndpoints.ModuleURL> CHARACTERISATION_MODULE = RmiEndpoints.ModuleURL
            .parameter("EventCharacterisationModuleInterface").required()
            .description("the EventCharacterisationModule to invoke");

    /** The accepted parameters. */
    public static final ParameterSchema PARAMETERS = followingSchema("EventCharacteriserControlModulePrototype")
            .and(CHARACTERISATION_MODULE);

    private final RmiEndpoints.ModuleURL characterisation;
    private final Map<String, Long> done = new ConcurrentHashMap<>();

    public EventCharacteriserControlModulePrototype(ParameterProvider p) {
        super(p, PARAMETERS, "EventCharacteriserControlModule");
        this.characterisation = CHARACTERISATION_MODULE.get(p);
        startChecking();
    }

    @Override
    protected Set<String> check() throws RemoteException, NotBoundException {
        ApplicationSpacesModuleInterface asm = appModule();
        Set<String> acted = new TreeSet<>();
        for (Followed f : followedSpaces(asm)) {
            String spaceID = f.spaceID();
            ApplicationSpaceStatus status = f.status();
            String name = f.partitioner();
            Map<String, Long> due = new TreeMap<>();
            for (Map.Entry<String, Long> e : status.channelExtractors().entrySet()) {
                if (!done.getOrDefault(spaceID + "\u0000" + e.getKey(), 0L).equals(e.getValue())) {
                    due.put(e.getKey(), e.getValue());
                }
            }
            if (due.isEmpty()) {
                continue;
            }
            if (runFor(spaceID, "characterising '" + spaceID + "'", () -> {
                boolean any = false;
                for (Map.Entry<String, Long> e : due.entrySet()) {
                    String task = "characterising '" + spaceID + "' on " + e.getKey();
                    try {
                        long t0 = System.nanoTime();
                        EventCharacteriser c = lookup(characterisation, EventCharacterisationModuleInterface.class)
                                .characteriseEvents(asm, spaceID, name, e.getKey());
                        long ms = (System.nanoTime() - t0) / 1_000_000;
                        done.put(spaceID + "\u0000" + e.getKey(), e.getValue());
                        invoked();
                        any = true;
                        succeeded(task);
                        String accuracy = c instanceof NeuralNetworkEventCharacteriser n && n.getTestAccuracy().isPresent()
                                ? String.format(java.util.Locale.ROOT, ", accuracy %.2f on %d held-out sets",
                                        n.getTestAccuracy().getAsDouble(), n.getTestSize()) : "";
                        log.info("{}: characterised '{}' on ChannelExtractor {} with {} in {} ms: {} on channels {}{}",
                                getID(), spaceID, e.getKey(), c.getClass().getSimpleName(), ms,
                                plural(c.getProvenance().numberOfPartitions(), "partition"), c.getCharacterisedChannels(),
                                accuracy);
                    } catch (RemoteException | NotBoundException | RuntimeException x) {
                        failed(task, x);
                    }
                }
                return any;
            })) {
                acted.add(spaceID);
            }
        }
        return acted;
    }

    @Override
    public Set<String> checkNow() {
        return checkNowInternal();
    }
}
