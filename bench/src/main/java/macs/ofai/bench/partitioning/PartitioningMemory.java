package macs.ofai.bench.partitioning;

import java.lang.management.ManagementFactory;
import java.lang.management.MemoryMXBean;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.demo.SyntheticSpaces;
import macs.ofai.learning.partitioning.GraphPartitioner;

/**
 * Memory of a synthetic space and of partitioning it, against the raw data (8-byte stamp + 8-byte
 * value a sample): {@code java -cp bench/target/benchmarks.jar macs.ofai.bench.partitioning.PartitioningMemory 10000}.
 * Heap figures are taken after a full GC; the peak is the JVM's own record of the heap's peak.
 */
public final class PartitioningMemory {
    private PartitioningMemory() {
    }

    public static void main(String[] args) {
        int sets = args.length > 0 ? Integer.parseInt(args[0]) : 1000;
        int channels = args.length > 1 ? Integer.parseInt(args[1]) : 16;
        int samples = args.length > 2 ? Integer.parseInt(args[2]) : 256;
        MemoryMXBean mx = ManagementFactory.getMemoryMXBean();
        long base = used(mx);
        long t0 = System.nanoTime();
        ApplicationSpace space = SyntheticSpaces.lift(sets, channels, samples, 0.01, 1);
        long t1 = System.nanoTime();
        long data = used(mx) - base;
        ManagementFactory.getMemoryPoolMXBeans().forEach(java.lang.management.MemoryPoolMXBean::resetPeakUsage);
        GraphPartitioner p = new GraphPartitioner(Part.POST);
        p.partition(space);
        long t2 = System.nanoTime();
        long peak = ManagementFactory.getMemoryPoolMXBeans().stream()
                .filter(m -> m.getType() == java.lang.management.MemoryType.HEAP)
                .mapToLong(m -> m.getPeakUsage().getUsed()).sum() - base;
        long after = used(mx) - base;
        double raw = (double) sets * channels * samples * 16;
        System.out.printf("sets=%d channels=%d samples=%d raw=%.0f MB%n", sets, channels, samples, raw / 1e6);
        System.out.printf("space in memory: %.0f MB (%.2f x raw), generated in %.1f s%n", data / 1e6, data / raw, (t1 - t0) / 1e9);
        System.out.printf("partitioned in %.1f s, %d DSGs; heap peak during partitioning %.0f MB (%.2f x raw); "
                + "retained with partitioner %.0f MB (%.2f x raw)%n", (t2 - t1) / 1e9, p.getNumberOfPartitions(),
                peak / 1e6, peak / raw, after / 1e6, after / raw);
        if (space.size() < 0) {
            System.out.println(space);
        }
    }

    private static long used(MemoryMXBean mx) {
        for (int i = 0; i < 3; i++) {
            System.gc();
        }
        return mx.getHeapMemoryUsage().getUsed();
    }
}
