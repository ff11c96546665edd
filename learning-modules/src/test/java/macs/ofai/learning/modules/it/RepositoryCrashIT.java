package macs.ofai.learning.modules.it;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.rmi.RemoteException;
import java.sql.Connection;
import java.sql.ResultSet;
import java.sql.Statement;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicLong;

import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

import macs.ofai.learning.modules.management.RmiEndpoints;
import macs.ofai.learning.modules.repository.AffordanceDatabase;
import macs.ofai.learning.modules.repository.AffordanceEvent;
import macs.ofai.learning.modules.repository.AffordanceRelation;
import macs.ofai.learning.modules.repository.BehaviourAffordances;
import macs.ofai.learning.modules.repository.DatabaseLocation;
import macs.ofai.learning.modules.repository.LearnedPartition;
import macs.ofai.learning.modules.repository.LearningRun;
import macs.ofai.learning.modules.rmi.AffordanceRepresentationRepositoryInterface;

/**
 * kill -9 of the repository module (a separate JVM started by ModuleManager from the project's
 * config) in the middle of a stream of pushes from three clients, three times, on SQLite and on a
 * real PostgreSQL server: after each kill every acknowledged push is in the database, read by
 * another program (plain JDBC) and by the restarted module, and two readers querying during the
 * pushes, one over RMI and one on the database itself, never saw a learning whose relations and
 * events were not all there.
 */
class RepositoryCrashIT {

    private static final int CLIENTS = 3;
    private static final int ROUNDS = 3;

    @TempDir
    Path dir;

    private ModuleProcesses procs;

    @AfterEach
    void stop() {
        if (procs != null) {
            procs.close();
        }
    }

    /** Push number {@code seq} of a client: {@code 1 + seq % 4} partitions; learnedAt = seq identifies it. */
    static BehaviourAffordances push(String behaviour, long seq) {
        int partitions = 1 + (int) (seq % 4);
        List<AffordanceEvent> events = new ArrayList<>();
        List<AffordanceRelation> relations = new ArrayList<>();
        List<LearnedPartition> learned = new ArrayList<>();
        TreeSet<String> sets = new TreeSet<>();
        for (int k = 0; k < partitions; k++) {
            AffordanceEvent o = new AffordanceEvent(AffordanceEvent.idOf(behaviour, "P", k, AffordanceEvent.Kind.OUTCOME),
                    AffordanceEvent.Kind.OUTCOME, behaviour, "P", k, Set.of("out " + k, "s" + seq), 2 + k, List.of());
            AffordanceEvent c = new AffordanceEvent(AffordanceEvent.idOf(behaviour, "P", k, AffordanceEvent.Kind.CUE),
                    AffordanceEvent.Kind.CUE, behaviour, "P", k, Set.of("cue " + k), 2 + k, List.of());
            events.add(o);
            events.add(c);
            relations.add(new AffordanceRelation(c.id(), behaviour, o.id(), 2 + k));
            TreeSet<String> members = new TreeSet<>();
            for (int i = 0; i < 2 + k; i++) {
                members.add("t" + seq + "-" + k + "-" + i);
            }
            sets.addAll(members);
            learned.add(new LearnedPartition(k, members, List.of()));
        }
        // trajectorySets = the number of partitions: what a reader checks the relations against
        return new BehaviourAffordances(behaviour, "crash", "P", seq, partitions, events, relations, Map.of(),
                "x.P", "POST", sets, learned);
    }

    @ParameterizedTest
    @EnumSource(TestDatabase.class)
    void killedDuringPushesLosesNothingAcknowledgedAndReadersNeverSeeHalfAPush(TestDatabase kind) throws Exception {
        Workspace.create(dir);
        DatabaseLocation database = Workspace.repositoryDatabase(dir, kind);
        procs = new ModuleProcesses(dir.resolve("logs"));
        procs.startRegistry();
        Map<String, BehaviourAffordances> acknowledged = new ConcurrentHashMap<>();
        List<BehaviourAffordances> everyAck = new CopyOnWriteArrayList<>();
        List<String> torn = new CopyOnWriteArrayList<>();
        AtomicLong consistentReads = new AtomicLong();
        AtomicLong sequence = new AtomicLong();
        for (int round = 0; round < ROUNDS; round++) {
            ModuleProcesses.Launched repo = procs.startModule(Workspace.config(dir, "AffordanceRepresentationRepository.xml"));
            AffordanceRepresentationRepositoryInterface stub = lookup();
            assertAllThere(acknowledged, stub, "after restart " + round);

            AtomicInteger acks = new AtomicInteger();
            CountDownLatch enough = new CountDownLatch(1);
            AtomicBoolean stopReading = new AtomicBoolean();
            List<Thread> threads = new ArrayList<>();
            for (int c = 0; c < CLIENTS; c++) {
                int client = c;
                threads.add(start(() -> {
                    for (int i = 0; ; i++) {
                        BehaviourAffordances b = push("client " + client + "/" + (i % 7), sequence.incrementAndGet());
                        try {
                            stub.putBehaviourAffordances(b);
                        } catch (RemoteException e) {
                            return; // the module died: this push was not acknowledged
                        }
                        acknowledged.put(b.behaviour(), b); // one client per behaviour: pushes in order
                        everyAck.add(b);
                        if (acks.incrementAndGet() >= 40 + 20 * client) {
                            enough.countDown();
                        }
                    }
                }));
            }
            // a planner over RMI, and another program on the database itself
            threads.add(start(() -> {
                while (!stopReading.get()) {
                    try {
                        for (String b : stub.getBehaviours()) {
                            BehaviourAffordances a = stub.getBehaviourAffordances(b);
                            if (a != null && (a.relations().size() != a.trajectorySets()
                                    || a.events().size() != 2 * a.trajectorySets())) {
                                torn.add("RMI: " + b + " run with " + a.relations().size() + " relations, "
                                        + a.events().size() + " events of " + a.trajectorySets() + " partitions");
                            }
                            consistentReads.incrementAndGet();
                        }
                    } catch (RemoteException e) {
                        return;
                    }
                }
            }));
            DatabaseLocation db = database;
            threads.add(start(() -> readDirectly(db, stopReading, torn, consistentReads)));

            assertTrue(enough.await(180, TimeUnit.SECONDS), procs.allOutput());
            repo.kill();
            stopReading.set(true);
            for (Thread t : threads) {
                t.join(60_000);
                assertTrue(!t.isAlive(), "a client or reader hung after the kill");
            }
            assertEquals(List.of(), torn, "a reader saw a half-written push");
            // every acknowledged push is in the database, read by plain JDBC right after the kill
            try (AffordanceDatabase read = AffordanceDatabase.openForReading(database)) {
                for (BehaviourAffordances b : everyAck) {
                    List<LearningRun> h = read.history(b.behaviour());
                    assertTrue(h.stream().anyMatch(r -> r.learnedAtMillis() == b.learnedAtMillis()
                                    && r.affordances() == b.relations().size()),
                            "round " + round + ": acknowledged push " + b.learnedAtMillis() + " of " + b.behaviour()
                                    + " is missing");
                }
                for (BehaviourAffordances b : acknowledged.values()) {
                    BehaviourAffordances current = read.get(b.behaviour());
                    assertNotNull(current);
                    // the current one is the acknowledged push, or the one in flight when the module died
                    assertTrue(current.learnedAtMillis() >= b.learnedAtMillis(), b.behaviour());
                    if (current.learnedAtMillis() == b.learnedAtMillis()) {
                        assertEquals(b, current, "round " + round);
                    }
                }
            }
        }
        ModuleProcesses.Launched last = procs.startModule(Workspace.config(dir, "AffordanceRepresentationRepository.xml"));
        assertAllThere(acknowledged, lookup(), "at the end");
        last.enter();
        assertEquals(0, last.waitFor(Duration.ofSeconds(60)), last.output());
        assertTrue(consistentReads.get() > 0, "the readers read nothing");
        System.out.println("RepositoryCrashIT " + kind + ": " + sequence.get() + " pushes sent, " + everyAck.size()
                + " acknowledged (" + acknowledged.size() + " behaviours) over " + ROUNDS + " kills, all there; " + consistentReads.get()
                + " reads during the pushes, none torn");
    }

    private static Thread start(Runnable r) {
        Thread t = new Thread(r);
        t.setDaemon(true);
        t.start();
        return t;
    }

    /** Reads the current learnings with plain JDBC until told to stop, noting any with relations or events missing. */
    private static void readDirectly(DatabaseLocation db, AtomicBoolean stop, List<String> torn, AtomicLong reads) {
        String sql = "SELECT r.behaviour, r.trajectory_sets,"
                + " (SELECT count(*) FROM affordance_triples t WHERE t.run_id = r.run_id),"
                + " (SELECT count(*) FROM event e WHERE e.run_id = r.run_id)"
                + " FROM behaviour b JOIN learning_run r ON r.run_id = b.current_run";
        try (Connection c = TestDatabase.connect(db)) {
            while (!stop.get()) {
                try (Statement st = c.createStatement(); ResultSet rs = st.executeQuery(sql)) {
                    while (rs.next()) {
                        int partitions = rs.getInt(2);
                        if (rs.getInt(3) != partitions || rs.getInt(4) != 2 * partitions) {
                            torn.add("JDBC: " + rs.getString(1) + " with " + rs.getInt(3) + " triples, " + rs.getInt(4)
                                    + " events of " + partitions + " partitions");
                        }
                        reads.incrementAndGet();
                    }
                } catch (java.sql.SQLException e) {
                    // SQLite: busy while the killed writer's lock is recovered; PostgreSQL: fine. Try again.
                    Thread.onSpinWait();
                }
            }
        } catch (java.sql.SQLException e) {
            torn.add("JDBC reader could not connect: " + e);
        }
    }

    private AffordanceRepresentationRepositoryInterface lookup() throws Exception {
        return RmiEndpoints.ModuleURL.parse("//127.0.0.1:" + procs.port() + "/AffordanceRepresentationRepository")
                .lookup(AffordanceRepresentationRepositoryInterface.class);
    }

    private static void assertAllThere(Map<String, BehaviourAffordances> acknowledged,
            AffordanceRepresentationRepositoryInterface repo, String when) throws RemoteException {
        for (BehaviourAffordances b : acknowledged.values()) {
            List<LearningRun> h = repo.getHistory(b.behaviour());
            assertTrue(h.stream().anyMatch(r -> r.learnedAtMillis() == b.learnedAtMillis()), when + ": " + b.behaviour());
            BehaviourAffordances current = repo.getBehaviourAffordances(b.behaviour());
            assertTrue(current.learnedAtMillis() >= b.learnedAtMillis(), when + ": " + b.behaviour());
        }
    }
}
