package macs.ofai.learning.modules.learningcontrol;

import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.partitioning.Partitioner;

/**
 * A test Partitioner that puts every set in one partition; partitioning a space whose ID starts
 * with "slow" waits until {@link #release()} (at most a minute), standing for a partitioning that
 * takes minutes.
 */
public final class BlockingPartitioner implements Partitioner {
    private static final long serialVersionUID = 1L;

    private static volatile CountDownLatch release = new CountDownLatch(1);
    private static final Set<String> started = ConcurrentHashMap.newKeySet();

    private final Part part;
    private final List<Set<String>> partitions = new ArrayList<>();

    public BlockingPartitioner(Part part) {
        this.part = part;
    }

    /** Lets waiting and later slow partitionings finish. */
    public static void release() {
        release.countDown();
    }

    /** Makes slow partitionings wait again; forgets which began. */
    public static void reset() {
        release = new CountDownLatch(1);
        started.clear();
    }

    /** Whether a partitioning of {@code spaceID} began. */
    public static boolean started(String spaceID) {
        return started.contains(spaceID);
    }

    @Override
    public Part getPart() {
        return part;
    }

    @Override
    public void partition(ApplicationSpace space) {
        started.add(space.getID());
        if (space.getID().startsWith("slow")) {
            try {
                if (!release.await(60, TimeUnit.SECONDS)) {
                    throw new IllegalStateException("never released");
                }
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new IllegalStateException(e);
            }
        }
        partitions.clear();
        partitions.add(new TreeSet<>(space.getTrajectorySetIDs()));
    }

    @Override
    public int getNumberOfPartitions() {
        return partitions.size();
    }

    @Override
    public Set<String> getMembers(int partition) {
        return partitions.get(partition);
    }

    @Override
    public List<Integer> query(TrajectorySet set) {
        return partitions.get(0).contains(set.getID()) ? List.of(0) : List.of();
    }

    @Override
    public double[] queryFulfilment(TrajectorySet set) {
        return new double[] {partitions.get(0).contains(set.getID()) ? 1.0 : 0.0};
    }

    @Override
    public Set<String> getRelevantChannels(int partition) {
        return Set.of();
    }
}
