package macs.ofai.bench.partitioning;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;

import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.TearDown;
import org.openjdk.jmh.annotations.Warmup;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.ApplicationSpacesModule;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.demo.SyntheticSpaces;
import macs.ofai.learning.io.MediaType;
import macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleReaderFactory;
import macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleWriterFactory;
import macs.ofai.learning.partitioning.GraphPartitioner;

/**
 * Partitioning synthetic application spaces ({@link SyntheticSpaces#lift}: 3 outcomes, 16
 * channels, 256 samples, 1 % noise) of 100, 1,000 and 10,000 TrajectorySets: in memory, and from
 * disk (read the module, partition, write a fresh {@code _new} durably), single shot per iteration.
 *
 * <pre>
 * ./mvnw -B -pl bench -am package -DskipTests
 * java -jar bench/target/benchmarks.jar PartitioningBenchmark -p sets=100,1000 -prof gc
 * </pre>
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.SingleShotTime)
@OutputTimeUnit(TimeUnit.SECONDS)
@Fork(value = 1, jvmArgsAppend = {"-Xmx16g", "--add-modules", "jdk.incubator.vector"})
@Warmup(iterations = 1)
@Measurement(iterations = 3)
public class PartitioningBenchmark {

    @Param({"100", "1000", "10000"})
    public int sets;

    @Param({"16"})
    public int channels;

    @Param({"256"})
    public int samples;

    private ApplicationSpace space;
    private Path folder;

    @Setup(Level.Trial)
    public void setUp() throws IOException {
        space = SyntheticSpaces.lift(sets, channels, samples, 0.01, 1);
        folder = Files.createTempDirectory("macs-bench-");
        ApplicationSpacesModule m = new ApplicationSpacesModule("bench");
        m.addApplicationSpace(space);
        ApplicationSpacesModuleWriterFactory.getWriter(MediaType.FILESYSTEM).write(m, folder.resolve("m").toString());
    }

    /** Every read–partition–write writes a new module: no set is left from the run before. */
    @Setup(Level.Iteration)
    public void removeWritten() throws IOException {
        delete(folder.resolve("m_new"));
    }

    @TearDown(Level.Trial)
    public void tearDown() throws IOException {
        delete(folder);
    }

    /** Deletes the tree {@code root}; nothing where it is absent. */
    static void delete(Path root) throws IOException {
        if (!Files.exists(root)) {
            return;
        }
        try (Stream<Path> s = Files.walk(root)) {
            for (Path p : s.sorted(Comparator.reverseOrder()).toList()) {
                Files.delete(p);
            }
        }
    }

    /** Partitioning a space already in memory. */
    @Benchmark
    public GraphPartitioner partitionInMemory() {
        GraphPartitioner p = new GraphPartitioner(Part.POST);
        p.partition(space);
        return p;
    }

    /** Reading the module from disk, partitioning, writing the module with the partitioner. */
    @Benchmark
    public GraphPartitioner readPartitionWrite() throws IOException {
        ApplicationSpacesModule m = ApplicationSpacesModuleReaderFactory.getReader(MediaType.FILESYSTEM)
                .read(folder.resolve("m").toString());
        ApplicationSpace s = m.getApplicationSpace("lift");
        GraphPartitioner p = new GraphPartitioner(Part.POST);
        p.partition(s);
        s.addPartitioner("GraphPartitioner", p);
        ApplicationSpacesModuleWriterFactory.getWriter(MediaType.FILESYSTEM).write(m, folder.resolve("m_new").toString());
        return p;
    }
}
