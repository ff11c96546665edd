package macs.ofai.learning.modules.repository;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.rmi.RemoteException;
import java.util.List;
import java.util.Set;

import macs.ofai.learning.characterisation.EventCharacteriser;
import macs.ofai.learning.modules.rmi.AffordanceRepresentationRepositoryInterface;
import macs.ofai.learning.parameters.Parameter;
import macs.ofai.tools.ParameterProvider;
import macs.ofai.tools.ParameterSchema;

/**
 * The Affordance Representation Repository as a module (spec 4.2, our specification): an
 * {@link AffordanceStore} in the folder of parameter {@code RepositoryLocation} (relative to the
 * config file), served over RMI. It survives restarts: what {@link #putBehaviourAffordances}
 * acknowledged is on disk. {@code stopModule()} compacts the store into one snapshot and closes it.
 */
public class AffordanceRepresentationRepository implements AffordanceRepresentationRepositoryInterface,
        AutoCloseable {

    /** {@code RepositoryLocation}: the folder of the store. */
    public static final Parameter<Path> LOCATION = Parameter.path("RepositoryLocation").required()
            .description("the folder of the affordance store");

    /** The accepted parameters. */
    public static final ParameterSchema PARAMETERS = ParameterSchema.of("AffordanceRepresentationRepository", LOCATION);

    private final String id;
    private final AffordanceStore store;

    /**
     * Opens the store of {@code RepositoryLocation}.
     *
     * @throws macs.ofai.tools.ParameterException if the parameter is missing or the store cannot be opened
     */
    public AffordanceRepresentationRepository(ParameterProvider p) {
        PARAMETERS.check(p);
        String mid = p.getModuleID();
        this.id = mid == null ? "AffordanceRepresentationRepository" : mid;
        Path dir = LOCATION.get(p);
        try {
            this.store = AffordanceStore.open(dir);
        } catch (IOException e) {
            throw p.error(LOCATION.name(), "cannot open the affordance store " + dir + ": " + e.getMessage(), e);
        }
        store.recoveryNotes().forEach(n -> System.err.println(id + ": " + n));
    }

    @Override
    public String getID() {
        return id;
    }

    @Override
    public void putBehaviourAffordances(BehaviourAffordances affordances) throws RemoteException {
        try {
            store.put(affordances);
        } catch (IOException | UncheckedIOException e) {
            throw new RemoteException(id + ": storing the affordances of '" + affordances.behaviour() + "' failed", e);
        }
    }

    @Override
    public boolean removeBehaviour(String behaviour) throws RemoteException {
        try {
            return store.remove(behaviour);
        } catch (IOException e) {
            throw new RemoteException(id + ": removing '" + behaviour + "' failed", e);
        }
    }

    @Override
    public Set<String> getBehaviours() {
        return store.behaviours();
    }

    @Override
    public BehaviourAffordances getBehaviourAffordances(String behaviour) {
        return store.get(behaviour);
    }

    @Override
    public List<Affordance> getAffordances(String behaviour) {
        return AffordanceQueries.affordances(store.all(), behaviour);
    }

    @Override
    public AffordanceEvent getEvent(String eventID) {
        return AffordanceQueries.event(store.all(), eventID);
    }

    @Override
    public List<OutcomePrediction> predictOutcomes(String behaviour, Set<String> cueEventIDs) {
        return AffordanceQueries.predict(store.all(), behaviour, cueEventIDs);
    }

    @Override
    public EventCharacteriser getEventCharacteriser(String behaviour, String name) {
        BehaviourAffordances b = store.get(behaviour);
        return b == null ? null : b.characterisers().get(name);
    }

    @Override
    public long getRevision() {
        return store.revision();
    }

    /** Compacts the store and closes it. */
    public void stopModule() throws IOException {
        try {
            store.compact();
        } finally {
            store.close();
        }
    }

    @Override
    public void close() throws IOException {
        store.close();
    }
}
