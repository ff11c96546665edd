package macs.ofai.learning.modules.learningcontrol;

import java.rmi.NotBoundException;
import java.rmi.RemoteException;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;
import java.util.concurrent.ConcurrentHashMap;

import macs.ofai.learning.channelExtraction.ChannelExtractor;
import macs.ofai.learning.characterisation.CueModel;
import macs.ofai.learning.characterisation.EventCharacteriser;
import macs.ofai.learning.characterisation.PrototypeEventCharacteriser;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.modules.management.RmiEndpoints;
import macs.ofai.learning.modules.repository.AffordanceEvent;
import macs.ofai.learning.modules.repository.AffordanceRelation;
import macs.ofai.learning.modules.repository.BehaviourAffordances;
import macs.ofai.learning.modules.repository.LearnedPartition;
import macs.ofai.learning.modules.rmi.AffordanceRepresentationRepositoryInterface;
import macs.ofai.learning.modules.rmi.ApplicationSpaceStatus;
import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;
import macs.ofai.learning.modules.rmi.DataSupplyControlModule;
import macs.ofai.learning.modules.rmi.DerivedObjects;
import macs.ofai.learning.parameters.Parameter;
import macs.ofai.learning.partitioning.GraphPartitioner;
import macs.ofai.learning.partitioning.Partitioner;
import macs.ofai.tools.ParameterProvider;
import macs.ofai.tools.ParameterSchema;

/**
 * Pushes what was learned into the Affordance Representation Repository (spec 3.1, 4.2): every
 * {@code UpdateInterval} seconds it compares, per space, the revisions of the followed Partitioner
 * ({@code Partitioner}, default the only one), the ChannelExtractors and the EventCharacterisers
 * with those last transferred, and where any changed it transfers the space's affordances to the
 * repository at {@code AffordanceRepresentationRepositoryInterface}, replacing the behaviour's
 * entry there.
 *
 * <p>The affordances of behaviour B with Partitioner P of n partitions ({@link #affordancesOf}):
 * for each partition k an OUTCOME event on the channels the OUTCOME ChannelExtractors found
 * relevant for k (P's own relevant channels where there is no OUTCOME extractor), a CUE event on
 * the channels the CUE ChannelExtractors found for k (none where they found none), and the
 * relation (cue, B, outcome) with the partition's number of TrajectorySets as support; with them
 * the Partitioner's provenance (class, Part, the space's TrajectorySets, each partition's members
 * and, for a GraphPartitioner, its DSG's nodes). An event
 * names the EventCharacterisers made from the extractors of its kind (the EventCharacterisation
 * module names them {@code <module>-<extractor>}), or every characteriser of the space where that
 * naming is not followed.
 *
 * <p>Where a CUE characteriser learned the space's cue events ({@link CueModel}, DESIGN 13), those
 * are the CUE events instead: cue event j (numbered by its lowest outcome partition) on its own
 * channels, with one relation (cue j, B, outcome k) per outcome k that followed it, its number of
 * TrajectorySets as support, so that a cue that cannot tell two outcomes apart says so with their
 * frequencies; an outcome no cue event foretells (a DSG holding smaller ones, or of sets without
 * the cue channels) has the relation (none, B, outcome) with its partition's support.
 */
public final class DataSupplyControl extends PollingControlModule implements DataSupplyControlModule {

    /** The accepted parameters. */
    /** {@code AffordanceRepresentationRepositoryInterface}: the repository the affordances go to. */
    public static final Parameter<RmiEndpoints.ModuleURL> REPOSITORY = RmiEndpoints.ModuleURL
            .parameter("AffordanceRepresentationRepositoryInterface").required()
            .description("the AffordanceRepresentationRepository the affordances go to");

    /** The accepted parameters. */
    public static final ParameterSchema PARAMETERS = followingSchema("DataSupplyControl").and(REPOSITORY);

    private final RmiEndpoints.ModuleURL repositoryURL;
    private final Map<String, String> transferred = new ConcurrentHashMap<>();

    public DataSupplyControl(ParameterProvider p) {
        super(p, PARAMETERS, "DataSupplyControlModule");
        this.repositoryURL = REPOSITORY.get(p);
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
            String fingerprint = name + "#" + status.partitioners().get(name) + new TreeMap<>(status.channelExtractors())
                    + new TreeMap<>(status.eventCharacterisers());
            if (fingerprint.equals(transferred.get(spaceID))) {
                continue;
            }
            String task = "transferring '" + spaceID + "'";
            if (runFor(spaceID, task, () -> {
                // the derived objects only: the affordances need no trajectory (DESIGN 9)
                DerivedObjects space = asm.getDerivedObjects(spaceID);
                if (space == null || space.partitioner(name) == null) {
                    return false;
                }
                BehaviourAffordances a = affordancesOf(space, name, asm.getID());
                lookup(repositoryURL, AffordanceRepresentationRepositoryInterface.class).putBehaviourAffordances(a);
                transferred.put(spaceID, fingerprint);
                invoked();
                succeeded(task);
                log.info("{}: pushed the affordances of '{}' (Partitioner {}, revision {}) to {}: {}, {} events, {} "
                        + "characterisers, from {} TrajectorySets", getID(), spaceID, name, status.partitioners().get(name),
                        repositoryURL, plural(a.relations().size(), "relation"), a.events().size(),
                        a.characterisers().size(), a.trajectorySets());
                return true;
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

    /** The affordances of {@code space} as learned by its Partitioner {@code partitionerName}. */
    public static BehaviourAffordances affordancesOf(ApplicationSpace space, String partitionerName,
            String appModuleID) {
        return affordancesOf(DerivedObjects.of(space, 0), partitionerName, appModuleID);
    }

    /** The affordances of a space's derived objects as learned by its Partitioner {@code partitionerName}. */
    public static BehaviourAffordances affordancesOf(DerivedObjects space, String partitionerName, String appModuleID) {
        String b = space.applicationSpaceID();
        Partitioner p = space.partitioner(partitionerName);
        Map<String, ChannelExtractor> outcome = new TreeMap<>();
        Map<String, ChannelExtractor> cue = new TreeMap<>();
        space.channelExtractors().forEach((n, e) -> (e.getType() == ChannelExtractor.Type.CUE ? cue : outcome).put(n, e));
        Map<String, EventCharacteriser> characterisers = new TreeMap<>(space.eventCharacterisers());
        List<String> outcomeChars = characterisersOf(characterisers, outcome.keySet());
        List<String> cueChars = characterisersOf(characterisers, cue.keySet());
        List<AffordanceEvent> events = new ArrayList<>();
        List<AffordanceRelation> relations = new ArrayList<>();
        List<LearnedPartition> partitions = new ArrayList<>();
        CueModel cues = cueModel(characterisers, cueChars);
        List<String> outcomeIDs = new ArrayList<>();
        for (int k = 0; k < p.getNumberOfPartitions(); k++) {
            int support = p.getMembers(k).size();
            partitions.add(new LearnedPartition(k, new TreeSet<>(p.getMembers(k)),
                    p instanceof GraphPartitioner g ? g.getDependencySubGraphs().get(k).nodes() : List.of()));
            Set<String> outChannels = outcome.isEmpty() ? new TreeSet<>(p.getRelevantChannels(k)) : channels(outcome, k);
            AffordanceEvent o = new AffordanceEvent(AffordanceEvent.idOf(b, partitionerName, k, AffordanceEvent.Kind.OUTCOME),
                    AffordanceEvent.Kind.OUTCOME, b, partitionerName, k, AffordanceEvent.sorted(outChannels), support,
                    outcomeChars);
            events.add(o);
            outcomeIDs.add(o.id());
            if (cues != null) {
                continue;
            }
            Set<String> cueChannels = channels(cue, k);
            String cueID = null;
            if (!cueChannels.isEmpty()) {
                AffordanceEvent c = new AffordanceEvent(AffordanceEvent.idOf(b, partitionerName, k, AffordanceEvent.Kind.CUE),
                        AffordanceEvent.Kind.CUE, b, partitionerName, k, AffordanceEvent.sorted(cueChannels), support,
                        cueChars);
                events.add(c);
                cueID = c.id();
            }
            relations.add(new AffordanceRelation(cueID, b, o.id(), support));
        }
        if (cues != null) {
            // the cue events learned (DESIGN 13): each with the outcomes that followed it, by their sets
            Set<Integer> foretold = new TreeSet<>();
            for (CueModel.CueEvent e : cues.getEvents()) {
                AffordanceEvent c = new AffordanceEvent(AffordanceEvent.idOf(b, partitionerName, e.number(),
                        AffordanceEvent.Kind.CUE), AffordanceEvent.Kind.CUE, b, partitionerName, e.number(),
                        AffordanceEvent.sorted(e.channels()), e.support(), cueChars);
                events.add(c);
                for (Map.Entry<Integer, Integer> o : e.outcomes().entrySet()) {
                    if (o.getKey() < outcomeIDs.size()) {
                        relations.add(new AffordanceRelation(c.id(), b, outcomeIDs.get(o.getKey()), o.getValue()));
                        foretold.add(o.getKey());
                    }
                }
            }
            for (int k = 0; k < outcomeIDs.size(); k++) {
                if (!foretold.contains(k)) { // a DSG holding smaller ones, or of sets without the cue channels
                    relations.add(new AffordanceRelation(null, b, outcomeIDs.get(k), p.getMembers(k).size()));
                }
            }
        }
        return new BehaviourAffordances(b, appModuleID, partitionerName, System.currentTimeMillis(), space.size(),
                events, relations, characterisers, p.getClass().getName(), String.valueOf(p.getPart()),
                space.trajectorySetIDs(), partitions);
    }

    /** The cue events learned by the first of {@code names} that learned any (a PrototypeEventCharacteriser on CUE channels). */
    private static CueModel cueModel(Map<String, EventCharacteriser> characterisers, List<String> names) {
        for (String n : names) {
            if (characterisers.get(n) instanceof PrototypeEventCharacteriser pc && pc.isCharacterised()
                    && pc.getCueModel().isPresent()) {
                return pc.getCueModel().get();
            }
        }
        return null;
    }

    private static Set<String> channels(Map<String, ChannelExtractor> extractors, int k) {
        Set<String> out = new TreeSet<>();
        for (ChannelExtractor e : extractors.values()) {
            if (k < e.getNumberOfPartitions()) {
                out.addAll(e.getRelevantChannels(k));
            }
        }
        return out;
    }

    /** The characterisers named {@code <module>-<extractor>} for these extractors; all where none is. */
    private static List<String> characterisersOf(Map<String, EventCharacteriser> all, Set<String> extractors) {
        List<String> out = new ArrayList<>();
        for (String n : all.keySet()) {
            for (String e : extractors) {
                if (n.endsWith("-" + e)) {
                    out.add(n);
                    break;
                }
            }
        }
        boolean anyNamed = all.keySet().stream().anyMatch(n -> n.contains("-"));
        return out.isEmpty() && !anyNamed ? new ArrayList<>(all.keySet()) : out;
    }
}
