package macs.ofai.bench.modules;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.sql.Connection;
import java.sql.DriverManager;
import java.sql.PreparedStatement;
import java.sql.ResultSet;
import java.sql.SQLException;
import java.sql.Statement;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Properties;
import java.util.Set;
import java.util.TreeSet;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;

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
import org.openjdk.jmh.annotations.Threads;
import org.openjdk.jmh.annotations.Warmup;

import macs.ofai.learning.modules.repository.AffordanceDatabase;
import macs.ofai.learning.modules.repository.AffordanceEvent;
import macs.ofai.learning.modules.repository.AffordanceRelation;
import macs.ofai.learning.modules.repository.BehaviourAffordances;
import macs.ofai.learning.modules.repository.DatabaseLocation;
import macs.ofai.learning.modules.repository.FeedbackPolicy;
import macs.ofai.learning.modules.repository.LearnedPartition;
import macs.ofai.learning.partitioning.DependencyNode;

/**
 * The Affordance Representation Repository's database: pushes per second and query latency, on
 * SQLite ({@code db=sqlite}, a file in a temporary folder on the build's disk, WAL, synchronous
 * FULL) and PostgreSQL ({@code db=postgresql}, the database of {@code -Dmacs.bench.jdbc}, password
 * from {@code MACS_REPOSITORY_PASSWORD}; {@code bench/repository-bench.sh} starts a server and
 * runs both). Each push is a behaviour's learning of 4 partitions (8 events, 4 relations, 4 DSGs
 * of 3 nodes, 40 member sets), committed before it returns; 100 behaviours are stored before the
 * queries.
 *
 * <p>The peer, in the same run: {@code bareCommit} inserts one row and commits on a plain JDBC
 * connection with the same durability (the floor any durable push pays), and
 * {@code bareTriplesQuery} asks the {@code affordance_triples} view directly, as a planner with
 * its own SQL client would.
 *
 * <pre>
 * java -jar bench/target/benchmarks.jar AffordanceRepositoryBenchmark -f 1 -wi 2 -i 3
 * bench/repository-bench.sh      # both databases
 * </pre>
 */
@State(Scope.Benchmark)
@Fork(value = 1, jvmArgsAppend = {"--enable-native-access=ALL-UNNAMED", "-Dorg.slf4j.simpleLogger.log.macs.ofai=warn"})
@Warmup(iterations = 2, time = 3)
@Measurement(iterations = 3, time = 5)
public class AffordanceRepositoryBenchmark {

    @Param({"sqlite"})
    public String db;

    private Path folder;
    private AffordanceDatabase database;
    private Connection bare;
    private PreparedStatement bareInsert;
    private PreparedStatement bareQuery;
    private final AtomicLong sequence = new AtomicLong();

    /** A learning of {@code partitions} partitions for {@code behaviour}. */
    static BehaviourAffordances learning(String behaviour, int partitions, long seq) {
        List<AffordanceEvent> events = new ArrayList<>();
        List<AffordanceRelation> relations = new ArrayList<>();
        List<LearnedPartition> learned = new ArrayList<>();
        TreeSet<String> sets = new TreeSet<>();
        for (int k = 0; k < partitions; k++) {
            AffordanceEvent o = new AffordanceEvent(AffordanceEvent.idOf(behaviour, "GraphPartitioner", k,
                    AffordanceEvent.Kind.OUTCOME), AffordanceEvent.Kind.OUTCOME, behaviour, "GraphPartitioner", k,
                    Set.of("Channel A", "Index Channel"), 10, List.of());
            AffordanceEvent c = new AffordanceEvent(AffordanceEvent.idOf(behaviour, "GraphPartitioner", k,
                    AffordanceEvent.Kind.CUE), AffordanceEvent.Kind.CUE, behaviour, "GraphPartitioner", k,
                    Set.of("Channel B"), 10, List.of());
            events.add(o);
            events.add(c);
            relations.add(new AffordanceRelation(c.id(), behaviour, o.id(), 10));
            TreeSet<String> members = new TreeSet<>();
            for (int i = 0; i < 10; i++) {
                members.add("ts" + k + "-" + i);
            }
            sets.addAll(members);
            learned.add(new LearnedPartition(k, members, List.of(DependencyNode.of("Index Channel", "Index", k),
                    DependencyNode.of("Channel A", "java.lang.Double-Area", k),
                    DependencyNode.of("Action A", "Action", 0))));
        }
        return new BehaviourAffordances(behaviour, "bench", "GraphPartitioner", seq, sets.size(), events, relations,
                Map.of(), "macs.ofai.learning.partitioning.GraphPartitioner", "POST", sets, learned);
    }

    @Setup(Level.Trial)
    public void open() throws IOException, SQLException {
        DatabaseLocation l;
        if (db.equals("sqlite")) {
            folder = Files.createTempDirectory(Path.of(System.getProperty("java.io.tmpdir")), "arr-bench-");
            l = DatabaseLocation.sqlite(folder);
        } else {
            String url = System.getProperty("macs.bench.jdbc");
            if (url == null) {
                throw new IllegalStateException("db=postgresql needs -Dmacs.bench.jdbc=jdbc:postgresql://…"
                        + " (bench/repository-bench.sh starts a server)");
            }
            l = DatabaseLocation.jdbc(url, System.getenv(DatabaseLocation.USER_VARIABLE),
                    System.getenv(DatabaseLocation.PASSWORD_VARIABLE));
        }
        database = AffordanceDatabase.open(l, FeedbackPolicy.DEFAULT);
        for (int b = 0; b < 100; b++) {
            database.put(learning("behaviour " + b, 4, sequence.incrementAndGet()));
        }
        Properties p = new Properties();
        if (l.dialect() == DatabaseLocation.Dialect.SQLITE) {
            p.setProperty("journal_mode", "WAL");
            p.setProperty("synchronous", "FULL");
        } else {
            p.setProperty("user", l.user());
            p.setProperty("password", l.password());
        }
        bare = DriverManager.getConnection(l.jdbcURL(), p);
        try (Statement st = bare.createStatement()) {
            st.execute("CREATE TABLE IF NOT EXISTS bench_bare (id BIGINT, payload TEXT)");
        }
        bare.setAutoCommit(false);
        bareInsert = bare.prepareStatement("INSERT INTO bench_bare (id, payload) VALUES (?, ?)");
        bareQuery = bare.prepareStatement("SELECT cue_event, outcome_event, support, outcome_channels, uses, failures"
                + " FROM affordance_triples WHERE behaviour = ?");
    }

    @TearDown(Level.Trial)
    public void close() throws IOException, SQLException {
        bare.close();
        database.close();
        if (folder != null) {
            try (var s = Files.walk(folder)) {
                s.sorted(java.util.Comparator.reverseOrder()).forEach(f -> f.toFile().delete());
            }
        }
    }

    /** One push (a new learning of one of 100 behaviours), committed. */
    @Benchmark
    @BenchmarkMode(Mode.Throughput)
    @OutputTimeUnit(TimeUnit.SECONDS)
    public long push() throws IOException {
        long s = sequence.incrementAndGet();
        return database.put(learning("behaviour " + (s % 100), 4, s));
    }

    /** Pushes from four threads at once (they queue for the one writer). */
    @Benchmark
    @BenchmarkMode(Mode.Throughput)
    @OutputTimeUnit(TimeUnit.SECONDS)
    @Threads(4)
    public long push4Clients() throws IOException {
        return push();
    }

    /** The peer: one row inserted and committed on a plain connection with the same durability. */
    @Benchmark
    @BenchmarkMode(Mode.Throughput)
    @OutputTimeUnit(TimeUnit.SECONDS)
    public int bareCommit() throws SQLException {
        synchronized (bareInsert) {
            bareInsert.setLong(1, sequence.incrementAndGet());
            bareInsert.setString(2, "x");
            int n = bareInsert.executeUpdate();
            bare.commit();
            return n;
        }
    }

    /** The affordances of one behaviour, as the RMI method returns them. */
    @Benchmark
    @BenchmarkMode(Mode.AverageTime)
    @OutputTimeUnit(TimeUnit.MICROSECONDS)
    public int listAffordances() throws IOException {
        return database.affordances("behaviour " + (sequence.incrementAndGet() % 100)).size();
    }

    /** The outcomes two cue events predict, over every behaviour. */
    @Benchmark
    @BenchmarkMode(Mode.AverageTime)
    @OutputTimeUnit(TimeUnit.MICROSECONDS)
    public int predict() throws IOException {
        long b = sequence.incrementAndGet() % 100;
        return database.predict(null, Set.of("behaviour " + b + "/GraphPartitioner/1/CUE",
                "behaviour " + ((b + 1) % 100) + "/GraphPartitioner/2/CUE")).size();
    }

    /** The peer query: affordance_triples of one behaviour on a plain connection. */
    @Benchmark
    @BenchmarkMode(Mode.AverageTime)
    @OutputTimeUnit(TimeUnit.MICROSECONDS)
    public int bareTriplesQuery() throws SQLException {
        synchronized (bareQuery) {
            bareQuery.setString(1, "behaviour " + (sequence.incrementAndGet() % 100));
            int n = 0;
            try (ResultSet rs = bareQuery.executeQuery()) {
                while (rs.next()) {
                    n++;
                }
            }
            bare.commit();
            return n;
        }
    }
}
