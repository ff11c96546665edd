package macs.ofai.learning.modules.repository;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.channels.FileChannel;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.List;
import java.util.Map;
import java.util.Set;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The repository's durable store: restarts, a torn last record, compaction, one writer at a time. */
class AffordanceStoreTest {

    @TempDir
    Path dir;

    static BehaviourAffordances entry(String behaviour, int partitions) {
        List<AffordanceEvent> events = new java.util.ArrayList<>();
        List<AffordanceRelation> relations = new java.util.ArrayList<>();
        for (int k = 0; k < partitions; k++) {
            AffordanceEvent o = new AffordanceEvent(AffordanceEvent.idOf(behaviour, "P", k, AffordanceEvent.Kind.OUTCOME),
                    AffordanceEvent.Kind.OUTCOME, behaviour, "P", k, Set.of("out " + k), 3 + k, List.of());
            AffordanceEvent c = new AffordanceEvent(AffordanceEvent.idOf(behaviour, "P", k, AffordanceEvent.Kind.CUE),
                    AffordanceEvent.Kind.CUE, behaviour, "P", k, Set.of("cue " + k), 3 + k, List.of());
            events.add(o);
            events.add(c);
            relations.add(new AffordanceRelation(c.id(), behaviour, o.id(), 3 + k));
        }
        return new BehaviourAffordances(behaviour, "m", "P", 1L, 10, events, relations, Map.of());
    }

    @Test
    void whatWasPutSurvivesAReopen() throws IOException {
        try (AffordanceStore s = AffordanceStore.open(dir)) {
            s.put(entry("lift", 2));
            s.put(entry("push", 1));
            s.put(entry("lift", 3)); // replaces
            assertTrue(s.remove("push"));
            assertFalse(s.remove("push"));
        }
        try (AffordanceStore s = AffordanceStore.open(dir)) {
            assertEquals(Set.of("lift"), s.behaviours());
            assertEquals(entry("lift", 3).events(), s.get("lift").events());
            assertNull(s.get("push"));
        }
    }

    @Test
    void aTornLastRecordIsCutOffAndTheRestReadsCleanly() throws IOException {
        try (AffordanceStore s = AffordanceStore.open(dir)) {
            s.put(entry("lift", 2));
            s.put(entry("push", 1));
        }
        Path log = dir.resolve(AffordanceStore.LOG);
        long size = Files.size(log);
        // a crash in the middle of appending a third record: its first bytes only
        try (AffordanceStore s = AffordanceStore.open(dir)) {
            s.put(entry("grasp", 4));
        }
        long full = Files.size(log);
        try (FileChannel c = FileChannel.open(log, StandardOpenOption.WRITE)) {
            c.truncate(size + (full - size) / 2);
        }
        assertEquals(Set.of("lift", "push"), AffordanceStore.openReadOnly(dir).behaviours(), "read-only sees the whole records");
        try (AffordanceStore s = AffordanceStore.open(dir)) {
            assertEquals(Set.of("lift", "push"), s.behaviours());
            assertEquals(1, s.recoveryNotes().size(), s.recoveryNotes().toString());
            s.put(entry("grasp", 1)); // appended after the cut, not after the torn bytes
        }
        try (AffordanceStore s = AffordanceStore.open(dir)) {
            assertEquals(Set.of("grasp", "lift", "push"), s.behaviours());
            assertTrue(s.recoveryNotes().isEmpty());
        }
    }

    @Test
    void aFlippedByteInTheLastRecordIsDetected() throws IOException {
        try (AffordanceStore s = AffordanceStore.open(dir)) {
            s.put(entry("lift", 2));
            s.put(entry("push", 1));
        }
        Path log = dir.resolve(AffordanceStore.LOG);
        byte[] b = Files.readAllBytes(log);
        b[b.length - 3] ^= 0x55;
        Files.write(log, b);
        try (AffordanceStore s = AffordanceStore.open(dir)) {
            assertEquals(Set.of("lift"), s.behaviours(), "the CRC refuses the damaged record");
        }
    }

    @Test
    void compactionKeepsEverythingAndEmptiesTheLog() throws IOException {
        try (AffordanceStore s = AffordanceStore.open(dir)) {
            for (int i = 0; i < AffordanceStore.COMPACT_AFTER + 10; i++) {
                s.put(entry("b" + (i % 7), 1 + i % 3));
            }
        }
        assertTrue(Files.exists(dir.resolve(AffordanceStore.SNAPSHOT)));
        assertTrue(Files.size(dir.resolve(AffordanceStore.LOG)) < 10 * 4096, "the log was folded into the snapshot");
        try (AffordanceStore s = AffordanceStore.open(dir)) {
            assertEquals(7, s.behaviours().size());
            int last = AffordanceStore.COMPACT_AFTER + 9;
            assertEquals(entry("b" + (last % 7), 1 + last % 3).events(), s.get("b" + (last % 7)).events());
        }
    }

    @Test
    void aCorruptSnapshotIsAnErrorNotSilence() throws IOException {
        try (AffordanceStore s = AffordanceStore.open(dir)) {
            s.put(entry("lift", 2));
            s.compact();
        }
        Path snap = dir.resolve(AffordanceStore.SNAPSHOT);
        byte[] b = Files.readAllBytes(snap);
        b[b.length / 2] ^= 0x01;
        Files.write(snap, b);
        IOException e = assertThrows(IOException.class, () -> AffordanceStore.open(dir));
        assertTrue(e.getMessage().contains("corrupt snapshot"), e.getMessage());
    }

    @Test
    void oneWriterAtATime() throws IOException {
        try (AffordanceStore s = AffordanceStore.open(dir)) {
            IOException e = assertThrows(IOException.class, () -> AffordanceStore.open(dir));
            assertTrue(e.getMessage().contains("in use"), e.getMessage());
        }
    }

    @Test
    void queriesFollowTheRelations() throws IOException {
        try (AffordanceStore s = AffordanceStore.open(dir)) {
            s.put(entry("lift", 2));
            s.put(entry("push", 2));
            List<Affordance> lift = AffordanceQueries.affordances(s.all(), "lift");
            assertEquals(2, lift.size());
            assertEquals("lift/P/1/OUTCOME", lift.get(0).outcome().id(), "by falling support");
            List<OutcomePrediction> p = AffordanceQueries.predict(s.all(), null, Set.of("lift/P/0/CUE", "push/P/1/CUE"));
            assertEquals(2, p.size());
            assertEquals(Set.of("lift/P/0/OUTCOME", "push/P/1/OUTCOME"),
                    Set.of(p.get(0).outcome().id(), p.get(1).outcome().id()));
            assertEquals(List.of("push/P/1/OUTCOME"), AffordanceQueries.predict(s.all(), "push",
                    Set.of("lift/P/0/CUE", "push/P/1/CUE")).stream().map(x -> x.outcome().id()).toList());
        }
    }

    @Test
    void anEntryMustBeConsistent() {
        AffordanceEvent o = new AffordanceEvent("x/P/0/OUTCOME", AffordanceEvent.Kind.OUTCOME, "x", "P", 0, Set.of(), 1, List.of());
        assertThrows(IllegalArgumentException.class, () -> new BehaviourAffordances("x", "m", "P", 0, 1, List.of(o),
                List.of(new AffordanceRelation("nowhere", "x", o.id(), 1)), Map.of()));
        assertThrows(IllegalArgumentException.class, () -> new BehaviourAffordances("y", "m", "P", 0, 1, List.of(o),
                List.of(), Map.of()));
    }
}
