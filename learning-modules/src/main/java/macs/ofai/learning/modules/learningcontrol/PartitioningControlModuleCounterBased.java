package macs.ofai.learning.modules.learningcontrol;

import java.rmi.NotBoundException;
import java.rmi.RemoteException;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import java.util.concurrent.ConcurrentHashMap;

import macs.ofai.learning.modules.management.RmiEndpoints;
import macs.ofai.learning.modules.repository.DoubtfulDsg;
import macs.ofai.learning.modules.rmi.AffordanceRepresentationRepositoryInterface;
import macs.ofai.learning.modules.rmi.ApplicationSpaceStatus;
import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;
import macs.ofai.learning.modules.rmi.PartitioningControlModule;
import macs.ofai.learning.modules.rmi.PartitioningModuleInterface;
import macs.ofai.learning.parameters.Parameter;
import macs.ofai.learning.partitioning.Partitioner;
import macs.ofai.tools.ParameterProvider;
import macs.ofai.tools.ParameterSchema;

/**
 * Partitions an ApplicationSpace when enough new TrajectorySets arrived (spec 3.3.3): every
 * {@code UpdateInterval} seconds it counts, per space of the observed ApplicationSpacesModule,
 * the TrajectorySets not included in the last partitioning, and when they number
 * {@code Threshold} or more it invokes {@link PartitioningModuleInterface#partition} of the module
 * at {@code PartitioningModuleInterface}.
 *
 * <p>"New" is by TrajectorySet ID: a set replaced under the same ID is not new. A space that
 * already holds a Partitioner of the partitioning module's ID when first seen counts its
 * present sets as included; one without starts from none, so its first {@code Threshold} sets
 * trigger the first partitioning. With {@code QuietAfter} S, a space whose sets stopped coming (none
 * new for S seconds) is partitioned with fewer new sets too, so that the last applications of a
 * session are learned from. (The spec says "exceeds"; we partition when the count reaches
 * the Threshold, so that Threshold 4 partitions at the 4th new set.) Spaces are partitioned side by
 * side ({@link PollingControlModule#runFor}): one long partitioning keeps no other space waiting.
 *
 * <p>Feedback (spec 5.1.5): where {@code AffordanceRepresentationRepositoryInterface} names the
 * repository, each check also asks it for the doubtful DSGs (predictions that failed beyond its
 * configured rate). A space with a doubtful DSG of the partitioning module's Partitioner is
 * re-partitioned at once, below the Threshold, when it holds a TrajectorySet newer than the
 * doubtful learning and one not included in this module's last partitioning; the new learning
 * then replaces the doubtful one in the repository. Without such a set it waits (logged once). A
 * repository that cannot be reached is reported as any unreachable module, and the counting goes on.
 */
public final class PartitioningControlModuleCounterBased extends PollingControlModule implements PartitioningControlModule {

    /** {@code Threshold}: new TrajectorySets of a space that trigger its partitioning. */
    public static final Parameter<Integer> THRESHOLD = Parameter.integer("Threshold", 1, Integer.MAX_VALUE).required()
            .description("new TrajectorySets of a space that trigger its partitioning");
    /** {@code PartitioningModuleInterface}: the PartitioningModule to invoke. */
    public static final Parameter<RmiEndpoints.ModuleURL> PARTITIONING_MODULE = RmiEndpoints.ModuleURL
            .parameter("PartitioningModuleInterface").required().description("the PartitioningModule to invoke");

    /** {@code AffordanceRepresentationRepositoryInterface}: the repository asked for doubtful DSGs. */
    public static final Parameter<RmiEndpoints.ModuleURL> REPOSITORY = RmiEndpoints.ModuleURL
            .parameter("AffordanceRepresentationRepositoryInterface").absentMeans("none: no feedback")
            .description("the AffordanceRepresentationRepository whose doubtful DSGs make their space re-partitioned"
                    + " at its next newer TrajectorySet (spec 5.1.5)");

    /** {@code QuietAfter}: seconds without a new set after which a space's fewer new sets are partitioned too. */
    public static final Parameter<Integer> QUIET_AFTER = Parameter.integer("QuietAfter", 1, 86_400)
            .absentMeans("never: only Threshold new sets trigger")
            .description("seconds without a new TrajectorySet in a space after which its new sets are partitioned even"
                    + " below Threshold (the applications stopped: learn from all of them)");

    /** The accepted parameters. */
    public static final ParameterSchema PARAMETERS = baseSchema("PartitioningControlModuleCounterBased")
            .and(THRESHOLD, PARTITIONING_MODULE, REPOSITORY, QUIET_AFTER);

    private final int threshold;
    private final RmiEndpoints.ModuleURL partitioningURL;
    private final Map<String, Set<String>> included = new ConcurrentHashMap<>();
    private final Map<String, Long> partitionings = new ConcurrentHashMap<>();
    private final RmiEndpoints.ModuleURL repositoryURL;
    private final Map<String, Long> relearnings = new ConcurrentHashMap<>();
    private final Set<String> waitingNoted = ConcurrentHashMap.newKeySet();
    private final Integer quietAfter;
    /** Per space: its number of sets when last looked at, and since when (System.nanoTime) it has had that many. */
    private final Map<String, long[]> lastChange = new ConcurrentHashMap<>();

    /** @throws macs.ofai.tools.ParameterException naming the parameter at fault */
    public PartitioningControlModuleCounterBased(ParameterProvider p) {
        super(p, PARAMETERS, "PartitioningControlModule");
        this.threshold = THRESHOLD.get(p);
        this.partitioningURL = PARTITIONING_MODULE.get(p);
        this.repositoryURL = REPOSITORY.get(p);
        this.quietAfter = QUIET_AFTER.get(p);
        startChecking();
    }

    public int getThreshold() {
        return threshold;
    }

    @Override
    protected Set<String> check() throws RemoteException, NotBoundException {
        ApplicationSpacesModuleInterface asm = appModule();
        PartitioningModuleInterface pm = lookup(partitioningURL, PartitioningModuleInterface.class);
        String partitionerName = pm.getID();
        Map<String, DoubtfulDsg> doubtful = doubtful(partitionerName);
        Set<String> acted = new TreeSet<>();
        for (String spaceID : asm.getApplicationSpaceIDs()) {
            ApplicationSpaceStatus status = asm.getStatus(spaceID);
            if (status == null) {
                continue;
            }
            Set<String> before = included.computeIfAbsent(spaceID, k ->
                    status.partitioners().containsKey(partitionerName) ? new HashSet<>(status.trajectorySetIDs())
                            : new HashSet<>());
            long fresh = status.trajectorySetIDs().stream().filter(id -> !before.contains(id)).count();
            boolean relearn = fresh > 0 && relearn(doubtful.get(spaceID), status.trajectorySetIDs());
            long now = System.nanoTime();
            long[] seen = lastChange.compute(spaceID, (k, v) -> v == null || v[0] != status.trajectorySets()
                    ? new long[] {status.trajectorySets(), now} : v);
            boolean quiet = quietAfter != null && fresh > 0 && now - seen[1] >= quietAfter * 1_000_000_000L;
            if (fresh < threshold && !relearn && !quiet) {
                continue;
            }
            String task = "partitioning '" + spaceID + "'";
            Set<String> present = new HashSet<>(status.trajectorySetIDs());
            if (runFor(spaceID, task, () -> {
                log.info("{}: partitioning '{}' ({} TrajectorySets, {} new) with {}", getID(), spaceID,
                        status.trajectorySets(), fresh, partitioningURL);
                long t0 = System.nanoTime();
                Partitioner result = pm.partition(asm, spaceID);
                long ms = (System.nanoTime() - t0) / 1_000_000;
                included.put(spaceID, present);
                partitionings.merge(spaceID, 1L, Long::sum);
                if (relearn && fresh < threshold) {
                    relearnings.merge(spaceID, 1L, Long::sum);
                }
                invoked();
                succeeded(task);
                log.info("{}: partitioned '{}': {} from {} TrajectorySets in {} ms", getID(), spaceID,
                        plural(result.getNumberOfPartitions(), "DSG"), status.trajectorySets(), ms);
                return true;
            })) {
                acted.add(spaceID);
            }
        }
        return acted;
    }

    /**
     * The latest doubtful DSG of {@code partitionerName} per space, from the repository; empty
     * without one or where it cannot be reached (reported as an outage).
     */
    private Map<String, DoubtfulDsg> doubtful(String partitionerName) {
        Map<String, DoubtfulDsg> out = new java.util.TreeMap<>();
        if (repositoryURL == null) {
            return out;
        }
        String task = "asking " + repositoryURL + " for doubtful DSGs";
        List<DoubtfulDsg> all;
        try {
            all = lookup(repositoryURL, AffordanceRepresentationRepositoryInterface.class).getDoubtfulDsgs();
            succeeded(task);
        } catch (RemoteException | NotBoundException | RuntimeException e) {
            failed(task, e);
            return out;
        }
        for (DoubtfulDsg d : all) {
            if (d.partitioner().equals(partitionerName)) {
                out.merge(d.behaviour(), d, (a, b) -> a.runID() >= b.runID() ? a : b);
            }
        }
        return out;
    }

    /** Whether doubtful DSG {@code d} (null: none) is to be re-learned now: the space holds a newer set. */
    private boolean relearn(DoubtfulDsg d, Set<String> spaceSets) {
        if (d == null) {
            return false;
        }
        long newer = spaceSets.stream().filter(id -> !d.trajectorySetIDs().contains(id)).count();
        if (newer == 0) {
            if (waitingNoted.add(d.behaviour() + "#" + d.runID() + "#" + d.dsg())) {
                log.info("{}: DSG {} of '{}' (run {}) is doubtful; waiting for a TrajectorySet newer than that learning",
                        getID(), d.dsg(), d.behaviour(), d.runID());
            }
            return false;
        }
        log.warn("{}: re-partitioning '{}': DSG {} of run {} is doubtful ({} of {} predictions failed), {} are newer"
                + " than that learning", getID(), d.behaviour(), d.dsg(), d.runID(), d.failures(), d.uses(),
                plural(newer, "TrajectorySet"));
        return true;
    }

    /** How many partitionings of the space were re-learnings for a doubtful DSG (below the Threshold). */
    public long getNumberOfRelearnings(String applicationSpaceID) {
        return relearnings.getOrDefault(applicationSpaceID, 0L);
    }

    @Override
    public Set<String> checkNow() {
        return checkNowInternal();
    }

    @Override
    public long getNumberOfPartitionings(String applicationSpaceID) {
        return partitionings.getOrDefault(applicationSpaceID, 0L);
    }
}
