package macs.ofai.learning.modules.repository;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.ObjectOutputStream;
import java.io.UncheckedIOException;
import java.nio.ByteBuffer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.zip.CRC32C;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

import macs.ofai.learning.characterisation.EventCharacteriser;
import macs.ofai.learning.characterisation.NeuralNetworkEventCharacteriser;
import macs.ofai.learning.characterisation.PrototypeEventCharacteriser;
import macs.ofai.learning.modules.it.TestDatabase;
import macs.ofai.tools.ParameterProvider;

/**
 * The one-time import of a store of the pre-database format: the fixture written by the old
 * AffordanceStore itself (see its README) imports to the affordances it holds, once; a damaged
 * snapshot, a foreign class and an oversized record are refused with the file and offset named.
 */
class RepositoryImportTest {

    private static final String FIXTURE = "/macs/ofai/learning/modules/repository/legacy-store/";

    @TempDir
    Path dir;

    /** A copy of the fixture store in {@code dir/store}. */
    private Path store() throws IOException {
        Path s = dir.resolve("store");
        Files.createDirectories(s);
        for (String f : List.of(AffordanceStore.SNAPSHOT, AffordanceStore.LOG)) {
            try (var in = RepositoryImportTest.class.getResourceAsStream(FIXTURE + f)) {
                Files.copy(in, s.resolve(f));
            }
        }
        return s;
    }

    private static String expected() throws IOException {
        try (var in = RepositoryImportTest.class.getResourceAsStream(FIXTURE + "expected.tsv")) {
            return new String(in.readAllBytes(), StandardCharsets.UTF_8);
        }
    }

    /** The entries in the fixture's expected.tsv form. */
    static String render(Map<String, BehaviourAffordances> entries) {
        StringBuilder b = new StringBuilder();
        for (BehaviourAffordances e : entries.values()) {
            b.append("behaviour\t").append(e.behaviour()).append('\t').append(e.applicationSpacesModule()).append('\t')
                    .append(e.partitioner()).append('\t').append(e.learnedAtMillis()).append('\t').append(e.trajectorySets())
                    .append('\n');
            for (AffordanceEvent ev : e.events()) {
                b.append("event\t").append(ev.id()).append('\t').append(ev.kind()).append('\t').append(ev.partition())
                        .append('\t').append(String.join(",", ev.channels())).append('\t').append(ev.support()).append('\t')
                        .append(String.join(",", ev.characterisers())).append('\n');
            }
            for (AffordanceRelation r : e.relations()) {
                b.append("relation\t").append(r.cueEventID() == null ? "-" : r.cueEventID()).append('\t')
                        .append(r.outcomeEventID()).append('\t').append(r.support()).append('\n');
            }
            for (Map.Entry<String, EventCharacteriser> c : e.characterisers().entrySet()) {
                EventCharacteriser v = c.getValue();
                b.append("characteriser\t").append(c.getKey()).append('\t').append(v.getClass().getName()).append('\t')
                        .append(String.join(",", v.getCharacterisedChannels())).append('\t')
                        .append(v instanceof PrototypeEventCharacteriser q ? "prototypes=" + q.getPrototypes().size()
                                : v instanceof NeuralNetworkEventCharacteriser n ? "testAccuracy=" + n.getTestAccuracy() : "")
                        .append('\n');
            }
        }
        return b.toString();
    }

    private static Map<String, BehaviourAffordances> all(AffordanceDatabase db) throws IOException {
        Map<String, BehaviourAffordances> out = new java.util.TreeMap<>();
        for (String b : db.behaviours()) {
            out.put(b, db.get(b));
        }
        return out;
    }

    @Test
    void theReaderReadsTheFixtureAsTheOldStoreHeldIt() throws IOException {
        AffordanceStore.Contents c = AffordanceStore.read(store());
        assertEquals(expected(), render(c.entries()));
        assertEquals(1, c.notes().size(), "the torn last record is noted: " + c.notes());
        assertTrue(c.notes().get(0).contains("unfinished last record"), c.notes().get(0));
    }

    @ParameterizedTest
    @EnumSource(TestDatabase.class)
    void aStoreOfTodaysFormatImportsToTheSameAffordancesOnce(TestDatabase kind) throws IOException {
        Path store = store();
        byte[] log = Files.readAllBytes(store.resolve(AffordanceStore.LOG));
        DatabaseLocation l = kind.location(dir, "import");
        try (AffordanceDatabase db = AffordanceDatabase.open(l, FeedbackPolicy.DEFAULT)) {
            RepositoryImport.Result r = RepositoryImport.importStore(store, db);
            assertTrue(r.imported());
            assertEquals(4, r.behaviours());
            assertEquals(expected(), render(all(db)), "the database holds what the old store held");
            assertEquals(List.of("import " + store), db.history("lift").stream().map(LearningRun::source).toList());
            assertFalse(RepositoryImport.importStore(store, db).imported(), "a second start imports nothing");
            assertEquals(1, db.history("lift").size());
        }
        assertArrayEquals(log, Files.readAllBytes(store.resolve(AffordanceStore.LOG)), "the old store is left as it was");
    }

    @ParameterizedTest
    @EnumSource(TestDatabase.class)
    void theModuleImportsAStoreFoundInItsFolderOnce(TestDatabase kind) throws IOException {
        Path folder = store(); // the folder of the old RepositoryLocation, now also that of the SQLite file
        Map<String, String> params = new java.util.HashMap<>();
        DatabaseLocation l;
        if (kind == TestDatabase.SQLITE) {
            params.put("RepositoryLocation", folder.toString());
            l = DatabaseLocation.sqlite(folder);
        } else {
            l = kind.location(dir, "moduleimport");
            params.put("JdbcURL", l.jdbcURL());
            params.put("JdbcUser", l.user());
            params.put("JdbcPasswordFile", macs.ofai.learning.modules.it.PostgresServer.shared().passwordFile(dir).toString());
            params.put("ImportStore", folder.toString());
        }
        for (int start = 0; start < 2; start++) {
            try (AffordanceRepresentationRepository repo = new AffordanceRepresentationRepository(
                    ParameterProvider.of(params, "AffordanceRepresentationRepository"))) {
                assertEquals(expected(), render(all(repo.database())), "start " + start);
                assertEquals(1, repo.getHistory("Action A").size(), "imported once, start " + start);
                assertEquals(l.description(), repo.getRepositoryStatus().database());
            }
        }
    }

    @Test
    void aDamagedSnapshotIsAnErrorNotSilence() throws IOException {
        Path store = store();
        Path snap = store.resolve(AffordanceStore.SNAPSHOT);
        byte[] b = Files.readAllBytes(snap);
        b[b.length / 2] ^= 0x01;
        Files.write(snap, b);
        IOException e = assertThrows(IOException.class, () -> AffordanceStore.read(store));
        assertTrue(e.getMessage().contains("corrupt snapshot") && e.getMessage().contains(snap.toString()), e.getMessage());
    }

    /** A store file holding {@code payloads} as records of the old format. */
    private static byte[] storeFile(byte[]... payloads) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        out.writeBytes("MACSARR1".getBytes(StandardCharsets.US_ASCII));
        for (byte[] p : payloads) {
            CRC32C crc = new CRC32C();
            crc.update(p);
            out.writeBytes(ByteBuffer.allocate(8).putInt(p.length).putInt((int) crc.getValue()).array());
            out.writeBytes(p);
        }
        return out.toByteArray();
    }

    private static byte[] serialised(Object o) {
        try {
            ByteArrayOutputStream b = new ByteArrayOutputStream();
            try (ObjectOutputStream out = new ObjectOutputStream(b)) {
                out.writeObject(o);
            }
            return b.toByteArray();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    @Test
    void aForeignClassInARecordIsRefusedBeforeItIsMade() throws IOException {
        Path store = dir.resolve("evil");
        Files.createDirectories(store);
        Path marker = dir.resolve("instantiated");
        Files.write(store.resolve(AffordanceStore.LOG), storeFile(serialised(new evil.Payload(marker))));
        IOException e = assertThrows(IOException.class, () -> AffordanceStore.read(store));
        assertTrue(e.getMessage().contains("record at byte 8 cannot be read"), e.getMessage());
        assertFalse(Files.exists(marker), "the foreign class was instantiated");
    }

    @Test
    void aRecordBeyondTheBoundIsRefused() throws IOException {
        Path store = dir.resolve("big");
        Files.createDirectories(store);
        Files.write(store.resolve(AffordanceStore.LOG), storeFile(new byte[AffordanceStore.MAX_RECORD + 1]));
        IOException e = assertThrows(IOException.class, () -> AffordanceStore.read(store));
        assertTrue(e.getMessage().contains("more than " + AffordanceStore.MAX_RECORD), e.getMessage());
    }

    @Test
    void aWholeRecordThatIsNoChangeIsRefused() throws IOException {
        Path store = dir.resolve("other");
        Files.createDirectories(store);
        Files.write(store.resolve(AffordanceStore.LOG), storeFile(serialised("just a string")));
        IOException e = assertThrows(IOException.class, () -> AffordanceStore.read(store));
        assertTrue(e.getMessage().contains("not a store change"), e.getMessage());
    }
}
