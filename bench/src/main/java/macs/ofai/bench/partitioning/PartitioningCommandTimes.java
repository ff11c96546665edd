package macs.ofai.bench.partitioning;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.stream.Stream;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.ApplicationSpacesModule;
import macs.ofai.learning.demo.SyntheticSpaces;
import macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleFileReader;
import macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleFileWriter;
import macs.ofai.learning.partitioning.PartitioningJob;

/**
 * The partitioning command of spec 5.4 ({@link PartitioningJob}) end to end on a stored synthetic
 * module ({@link SyntheticSpaces#lift}, 16 channels × 256 samples a set), phase by phase: read,
 * partition, the text and dot outputs, writing {@code <location>_new}. Each round first removes
 * the {@code _new} of the round before, so that every round writes a new one (the "new" case);
 * with {@code --existing} the {@code _new} of the round before stays and is replaced (the
 * "existing" case). Prints every round, then the median of each phase and the load average, which
 * on a shared machine says how much of the two cores the run had. For reading it also prints the
 * XML read per second of wall time and per CPU second of the process (the latter hardly depends
 * on how many other processes share the cores; compare it with the single-file parse rate per
 * core of {@code TrajectoryXmlBenchmark}).
 *
 * <p>What is in the page cache decides the reading. Before each round (outside the times) the
 * module's files are read once ({@code --cache warm}, the default: every file in the cache, the
 * case the figures in README.md are for), the caches are dropped ({@code --cache cold}, root only:
 * every file from the device), or nothing is done ({@code --cache as-is}). Each round also prints
 * how many bytes the process had to fetch from the device while reading ({@code read_bytes} of
 * {@code /proc/self/io}): a machine that reclaims memory not used for a minute (some virtual
 * machines run such a reclaimer) drops part of a module between rounds, and this shows it. The
 * deletion of the last round's {@code _new} is written back ({@code sync}) before the round, so
 * that the round's own {@code syncfs} does not pay for it; the collectors' time of each round is
 * printed too.
 *
 * <pre>
 * java -Xmx16g -XX:+UseParallelGC --add-modules jdk.incubator.vector -cp bench/target/benchmarks.jar \
 *     macs.ofai.bench.partitioning.PartitioningCommandTimes \
 *     [--existing] [--rounds N] [--dir FOLDER] [--cache warm|cold|as-is] SETS
 * </pre>
 * ({@code -XX:+UseParallelGC} and the vector module: the options {@code bin/PartitioningModule}
 * starts the command with.) The module is generated once into {@code FOLDER/lift-SETS} (default: a folder under
 * {@code java.io.tmpdir}, kept between runs) and reused.
 */
public final class PartitioningCommandTimes {
    private PartitioningCommandTimes() {
    }

    public static void main(String[] args) throws IOException {
        int sets = 10_000;
        int rounds = 3;
        boolean existing = false;
        String cache = "warm";
        Path dir = Path.of(System.getProperty("java.io.tmpdir"), "macs-partitioning-times");
        for (int i = 0; i < args.length; i++) {
            switch (args[i]) {
                case "--existing" -> existing = true;
                case "--rounds" -> rounds = Integer.parseInt(args[++i]);
                case "--dir" -> dir = Path.of(args[++i]);
                case "--cache" -> {
                    cache = args[++i];
                    if (!List.of("warm", "cold", "as-is").contains(cache)) {
                        throw new IllegalArgumentException("--cache: warm, cold or as-is, not " + cache);
                    }
                }
                default -> sets = Integer.parseInt(args[i]);
            }
        }
        Path module = dir.resolve("lift-" + sets);
        if (!Files.isDirectory(module)) {
            System.out.printf("generating %d sets into %s%n", sets, module);
            ApplicationSpacesModule m = new ApplicationSpacesModule(module.getFileName().toString());
            m.addApplicationSpace(SyntheticSpaces.lift(sets, 16, 256, 0.01, 1));
            Files.createDirectories(dir);
            new ApplicationSpacesModuleFileWriter().write(m, module);
            m = null;
        }
        long xmlBytes;
        try (Stream<Path> files = Files.walk(module)) {
            xmlBytes = files.filter(f -> f.getFileName().toString().equals("trajectory.xml"))
                    .mapToLong(f -> f.toFile().length()).sum();
        }
        System.out.printf(Locale.ROOT, "%s: %.0f MB of trajectory XML%n", module, xmlBytes / 1e6);
        com.sun.management.OperatingSystemMXBean os = (com.sun.management.OperatingSystemMXBean)
                java.lang.management.ManagementFactory.getOperatingSystemMXBean();
        Path out = dir.resolve("outputs");
        Path newLocation = module.resolveSibling(module.getFileName() + "_new");
        List<double[]> times = new ArrayList<>();
        for (int r = 0; r < rounds; r++) {
            if (!existing) {
                delete(newLocation);
            }
            deleteBackups(module);
            // the deletions' metadata (and, with the discard mount option, their discards) go to the
            // device now, not in the round's own syncfs
            sync();
            switch (cache) {
                case "warm" -> warm(module);
                case "cold" -> dropCaches();
                default -> { }
            }
            System.gc();
            long disk0 = diskReadBytes();
            long gc0 = gcMillis();
            long[] marks = new long[5];
            long[] cpu = new long[2];
            long[] disk = new long[1];
            marks[0] = System.nanoTime();
            cpu[0] = os.getProcessCpuTime();
            PartitioningJob.partition(module, "lift", out, false, line -> {
                long now = System.nanoTime();
                if (line.startsWith("read ")) {
                    marks[1] = now;
                    cpu[1] = os.getProcessCpuTime();
                    disk[0] = diskReadBytes();
                } else if (line.startsWith("partitioned ")) {
                    marks[2] = now;
                } else if (line.startsWith("writing ")) {
                    marks[3] = now;
                }
            });
            marks[4] = System.nanoTime();
            long gcRound = gcMillis() - gc0;
            double[] t = new double[7];
            for (int k = 0; k < 4; k++) {
                t[k] = (marks[k + 1] - marks[k]) / 1e9;
            }
            t[4] = (marks[4] - marks[0]) / 1e9;
            t[5] = xmlBytes / 1e6 / t[0];
            t[6] = xmlBytes / 1e6 / ((cpu[1] - cpu[0]) / 1e9);
            times.add(t);
            System.out.printf(Locale.ROOT, "round %d: read %.2f s (%.0f MB/s, %.0f MB per CPU second, %.0f MB from the"
                    + " device), partition %.2f s, outputs %.2f s, write %.2f s, total %.2f s (of which collecting garbage %.2f s;"
                    + " cache %s; load %s)%n", r, t[0], t[5], t[6], disk0 < 0 ? Double.NaN : (disk[0] - disk0) / 1e6,
                    t[1], t[2], t[3], t[4], gcRound / 1e3, cache, load());
        }
        double[] med = new double[7];
        for (int k = 0; k < 7; k++) {
            double[] col = new double[times.size()];
            for (int r = 0; r < col.length; r++) {
                col[r] = times.get(r)[k];
            }
            Arrays.sort(col);
            med[k] = col[col.length / 2];
        }
        System.out.printf(Locale.ROOT, "median of %d (%s _new): read %.2f s (%.0f MB/s, %.0f MB per CPU second),"
                + " partition %.2f s, outputs %.2f s, write %.2f s, total %.2f s; %d sets; load %s; %d processors%n",
                rounds, existing ? "existing" : "new", med[0], med[5], med[6], med[1], med[2], med[3], med[4], sets,
                load(), Runtime.getRuntime().availableProcessors());
        ApplicationSpace check = new ApplicationSpacesModuleFileReader().read(newLocation).getApplicationSpace("lift");
        System.out.printf("%s holds %d sets%n", newLocation, check.size());
    }

    /** Reads every file of {@code module} once, so that the round finds them in the page cache. */
    private static void warm(Path module) throws IOException {
        long t0 = System.nanoTime();
        long bytes = 0;
        byte[] buf = new byte[1 << 16];
        try (Stream<Path> files = Files.walk(module)) {
            for (Path f : files.filter(Files::isRegularFile).toList()) {
                try (var in = Files.newInputStream(f)) {
                    for (int n; (n = in.read(buf)) > 0; ) {
                        bytes += n;
                    }
                }
            }
        }
        System.out.printf(Locale.ROOT, "  (cache warmed: %.0f MB read in %.1f s)%n", bytes / 1e6,
                (System.nanoTime() - t0) / 1e9);
    }

    /**
     * Drops the page cache (Linux, root), so that the round reads from the device; called right
     * after {@link #sync}, so nothing dirty is left to write back first.
     */
    private static void dropCaches() throws IOException {
        try {
            Files.writeString(Path.of("/proc/sys/vm/drop_caches"), "3");
        } catch (IOException e) {
            throw new IOException("--cache cold needs root (it writes /proc/sys/vm/drop_caches): " + e, e);
        }
    }

    /** Writes everything dirty back to the devices ({@code sync}), outside the times. */
    private static void sync() throws IOException {
        try {
            new ProcessBuilder("sync").inheritIO().start().waitFor();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new java.io.InterruptedIOException("interrupted while syncing");
        }
    }

    /** Milliseconds the collectors have spent so far (pauses, and concurrent cycles where counted). */
    private static long gcMillis() {
        long ms = 0;
        for (var gc : java.lang.management.ManagementFactory.getGarbageCollectorMXBeans()) {
            ms += Math.max(0, gc.getCollectionTime());
        }
        return ms;
    }

    /** Bytes this process has had fetched from storage so far ({@code /proc/self/io}), or −1. */
    private static long diskReadBytes() {
        try {
            for (String line : Files.readAllLines(Path.of("/proc/self/io"))) {
                if (line.startsWith("read_bytes:")) {
                    return Long.parseLong(line.substring("read_bytes:".length()).strip());
                }
            }
        } catch (IOException | NumberFormatException e) {
            // not Linux, or not readable
        }
        return -1;
    }

    private static String load() {
        try {
            return Files.readString(Path.of("/proc/loadavg")).strip();
        } catch (IOException e) {
            return "unknown";
        }
    }

    private static void deleteBackups(Path module) throws IOException {
        try (Stream<Path> s = Files.list(module.getParent())) {
            for (Path p : s.toList()) {
                if (p.getFileName().toString().startsWith(module.getFileName() + "_new.")) {
                    delete(p);
                }
            }
        }
    }

    private static void delete(Path root) throws IOException {
        PartitioningBenchmark.delete(root);
    }
}
