package macs.ofai.learning.modules.learningcontrol;

import java.rmi.NotBoundException;
import java.rmi.RemoteException;
import java.util.HashSet;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import java.util.concurrent.ConcurrentHashMap;

import macs.ofai.learning.modules.management.RmiEndpoints;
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
 * trigger the first partitioning. (The spec says "exceeds"; we partition when the count reaches
 * the Threshold, so that Threshold 4 partitions at the 4th new set.) Spaces are partitioned side by
 * side ({@link PollingControlModule#runFor}): one long partitioning keeps no other space waiting.
 */
public final class PartitioningControlModuleCounterBased extends PollingControlModule implements PartitioningControlModule {

    /** The accepted parameters. */
    /** {@code Threshold}: new TrajectorySets of a space that trigger its partitioning. */
    public static final Parameter<Integer> THRESHOLD = Parameter.integer("Threshold", 1, Integer.MAX_VALUE).required()
            .description("new TrajectorySets of a space that trigger its partitioning");
    /** {@code PartitioningModuleInterface}: the PartitioningModule to invoke. */
    public static final Parameter<RmiEndpoints.ModuleURL> PARTITIONING_MODULE = RmiEndpoints.ModuleURL
            .parameter("PartitioningModuleInterface").required().description("the PartitioningModule to invoke");

    /** The accepted parameters. */
    public static final ParameterSchema PARAMETERS = baseSchema("PartitioningControlModuleCounterBased")
            .and(THRESHOLD, PARTITIONING_MODULE);

    private final int threshold;
    private final RmiEndpoints.ModuleURL partitioningURL;
    private final Map<String, Set<String>> included = new ConcurrentHashMap<>();
    private final Map<String, Long> partitionings = new ConcurrentHashMap<>();

    /** @throws macs.ofai.tools.ParameterException naming the parameter at fault */
    public PartitioningControlModuleCounterBased(ParameterProvider p) {
        super(p, PARAMETERS, "PartitioningControlModule");
        this.threshold = THRESHOLD.get(p);
        this.partitioningURL = PARTITIONING_MODULE.get(p);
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
            if (fresh < threshold) {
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

    @Override
    public Set<String> checkNow() {
        return checkNowInternal();
    }

    @Override
    public long getNumberOfPartitionings(String applicationSpaceID) {
        return partitionings.getOrDefault(applicationSpaceID, 0L);
    }
}
