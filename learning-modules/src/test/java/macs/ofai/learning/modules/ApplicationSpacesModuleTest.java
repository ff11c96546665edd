package macs.ofai.learning.modules;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleFileReader;
import macs.ofai.learning.modules.it.TestSets;
import macs.ofai.learning.partitioning.GraphPartitioner;
import macs.ofai.tools.ParameterException;
import macs.ofai.tools.ParameterProvider;

/** The ApplicationSpacesModule's parameters, durability, recovery marker and status (spec 3.3.1). */
class ApplicationSpacesModuleTest {

    @TempDir
    Path dir;

    private Map<String, String> writer(String id) {
        Map<String, String> p = new HashMap<>();
        if (id != null) {
            p.put("ID", id);
        }
        p.put("ModuleLocationWriter", dir.resolve("m").toString());
        p.put("MediatypeWriter", "filesystem");
        p.put("ApplicationSpacesModuleWriterPackage", "DEFAULT");
        return p;
    }

    @Test
    void parametersAreCheckedByName() {
        ParameterException e = assertThrows(ParameterException.class,
                () -> new ApplicationSpacesModule(ParameterProvider.of(Map.of())));
        assertEquals("ID", e.getParameter());
        e = assertThrows(ParameterException.class, () -> new ApplicationSpacesModule(ParameterProvider.of(Map.of(
                "ID", "x", "ModuleLocationReader", "a", "MediatypeReader", "filesystem",
                "ApplicationSpacesModuleReaderPackage", "DEFAULT"))));
        assertTrue(e.getMessage().contains("not both"), e.getMessage());
        Map<String, String> partial = writer("x");
        partial.remove("MediatypeWriter");
        e = assertThrows(ParameterException.class, () -> new ApplicationSpacesModule(ParameterProvider.of(partial)));
        assertEquals("MediatypeWriter", e.getParameter());
        Map<String, String> medium = writer("x");
        medium.put("MediatypeWriter", "punchcards");
        e = assertThrows(ParameterException.class, () -> new ApplicationSpacesModule(ParameterProvider.of(medium)));
        assertEquals("MediatypeWriter", e.getParameter());
        e = assertThrows(ParameterException.class, () -> new ApplicationSpacesModule(ParameterProvider.of(Map.of(
                "ModuleLocationReader", dir.resolve("nothing").toString(), "MediatypeReader", "filesystem",
                "ApplicationSpacesModuleReaderPackage", "DEFAULT"))));
        assertEquals("ModuleLocationReader", e.getParameter());
    }

    @Test
    void eachAddIsStoredWhenItReturnsAndAnUncleanStopIsRecovered() throws Exception {
        ApplicationSpacesModule m = new ApplicationSpacesModule(ParameterProvider.of(writer("learned")));
        assertFalse(Files.exists(dir.resolve("m")), "nothing is written before the first add");
        m.addTrajectorySet("lift", TestSets.of("a", 2, 10));
        m.addTrajectorySet("lift", TestSets.of("b", 2, 10));
        assertTrue(Files.exists(dir.resolve("m.open")));
        ApplicationSpace stored = new ApplicationSpacesModuleFileReader().read(dir.resolve("m")).getApplicationSpace("lift");
        assertEquals(Set.of("a", "b"), stored.getTrajectorySetIDs());
        m.close(); // as if killed: no save, the marker stays

        // the same parameters ("a new module learned") recover the acknowledged sets
        ApplicationSpacesModule again = new ApplicationSpacesModule(ParameterProvider.of(writer("learned")));
        assertEquals(Set.of("a", "b"), again.getTrajectorySetIDs("lift"));
        assertEquals(TestSets.of("a", 2, 10), again.getTrajectorySet("lift", "a"));
        again.addTrajectorySet("lift", TestSets.of("c", 2, 10));
        again.stopModule();
        assertFalse(Files.exists(dir.resolve("m.open")), "a clean stop removes the marker");
        assertThrows(IllegalStateException.class, () -> again.addTrajectorySet("lift", TestSets.of("d", 2, 10)));

        // after a clean stop, ID means a new module: it would replace the store, so it refuses
        ParameterException refused = assertThrows(ParameterException.class,
                () -> new ApplicationSpacesModule(ParameterProvider.of(writer("learned"))));
        assertEquals("ModuleLocationWriter", refused.getParameter());
        ApplicationSpacesModule continued = new ApplicationSpacesModule(ParameterProvider.of(Map.of(
                "ModuleLocationReader", dir.resolve("m").toString(), "MediatypeReader", "filesystem",
                "ApplicationSpacesModuleReaderPackage", "DEFAULT")));
        assertEquals(Set.of("a", "b", "c"), continued.getTrajectorySetIDs("lift"));
    }

    @Test
    void statusCountsAddsAndRevisions() throws Exception {
        ApplicationSpacesModule m = new ApplicationSpacesModule(ParameterProvider.of(Map.of("ID", "x")));
        assertNull(m.getStatus("lift"));
        assertThrows(IllegalArgumentException.class, () -> m.addPartitioner("lift", "P", new GraphPartitioner(Part.POST)));
        m.addTrajectorySet("lift", TestSets.of("a", 1, 5));
        m.addTrajectorySet("lift", TestSets.of("a", 1, 5));
        m.addTrajectorySet("lift", TestSets.of("b", 1, 5));
        GraphPartitioner p = new GraphPartitioner(Part.POST);
        p.partition(m.getApplicationSpace("lift"));
        m.addPartitioner("lift", "P", p);
        m.addPartitioner("lift", "P", p);
        var s = m.getStatus("lift");
        assertEquals(2, s.trajectorySets());
        assertEquals(3, s.trajectorySetAdds());
        assertEquals(Map.of("P", 2L), s.partitioners());
        assertThrows(IllegalArgumentException.class, () -> m.addTrajectorySet(" ", TestSets.of("c", 1, 5)));
        assertThrows(IllegalArgumentException.class, () -> m.addTrajectorySet("lift", null));
        assertThrows(IllegalStateException.class, m::save, "no writer configured");

        ApplicationSpace copy = m.getApplicationSpace("lift");
        copy.addTrajectorySet(TestSets.of("z", 1, 5));
        assertEquals(2, m.getNumberOfTrajectorySets("lift"), "a caller's copy does not change the module");
    }

    /** Every file and folder below {@code root} with the bytes of each file. */
    private static TreeMap<String, String> snapshot(Path root) throws IOException {
        return macs.ofai.learning.io.IoTestData.snapshot(root);
    }

    /** A store written by a module that stopped cleanly: sets a and b of space lift. */
    private TreeMap<String, String> storeStoppedCleanly() throws Exception {
        ApplicationSpacesModule m = new ApplicationSpacesModule(ParameterProvider.of(writer("learned")));
        m.addTrajectorySet("lift", TestSets.of("a", 2, 10));
        m.addTrajectorySet("lift", TestSets.of("b", 2, 10));
        m.stopModule();
        assertFalse(Files.exists(dir.resolve("m.open")));
        return snapshot(dir.resolve("m"));
    }

    @Test
    void anEmptyModuleOverAnExistingStoreRefusesToStartAndLeavesItByteIdentical() throws Exception {
        TreeMap<String, String> before = storeStoppedCleanly();
        ParameterException e = assertThrows(ParameterException.class,
                () -> new ApplicationSpacesModule(ParameterProvider.of(writer("learned"))));
        assertEquals("ModuleLocationWriter", e.getParameter());
        assertTrue(e.getMessage().contains(dir.resolve("m").toString()), e.getMessage());
        assertTrue(e.getMessage().contains("ExistingWriterLocation"), e.getMessage());
        assertEquals(before, snapshot(dir.resolve("m")), "the store is byte-identical");
        assertFalse(Files.exists(dir.resolve("m.open")));

        // a module read from elsewhere would replace it too
        Path other = dir.resolve("other");
        new macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleFileWriter().write(
                new macs.ofai.learning.data.ApplicationSpacesModule("other"), other);
        Map<String, String> fromElsewhere = writer(null);
        fromElsewhere.putAll(Map.of("ModuleLocationReader", other.toString(), "MediatypeReader", "filesystem",
                "ApplicationSpacesModuleReaderPackage", "DEFAULT"));
        e = assertThrows(ParameterException.class, () -> new ApplicationSpacesModule(ParameterProvider.of(fromElsewhere)));
        assertTrue(e.getMessage().contains("the module read from " + other), e.getMessage());
        assertEquals(before, snapshot(dir.resolve("m")));

        // reading and writing the store itself replaces nothing
        Map<String, String> same = writer(null);
        same.putAll(Map.of("ModuleLocationReader", dir.resolve("m").toString(), "MediatypeReader", "filesystem",
                "ApplicationSpacesModuleReaderPackage", "DEFAULT"));
        ApplicationSpacesModule continued = new ApplicationSpacesModule(ParameterProvider.of(same));
        assertEquals(Set.of("a", "b"), continued.getTrajectorySetIDs("lift"));
        continued.close();
        assertEquals(before, snapshot(dir.resolve("m")));
    }

    @Test
    void backupKeepsTheOldStoreAsItWasAndStartsAnew() throws Exception {
        TreeMap<String, String> before = storeStoppedCleanly();
        Map<String, String> p = writer("learned");
        p.put("ExistingWriterLocation", "backup");
        ApplicationSpacesModule m = new ApplicationSpacesModule(ParameterProvider.of(p));
        assertEquals(before, snapshot(dir.resolve("m")), "nothing happens before the first write");
        m.addTrajectorySet("lift", TestSets.of("c", 2, 10));
        m.stopModule();
        List<Path> backups;
        try (Stream<Path> s = Files.list(dir)) {
            backups = s.filter(f -> f.getFileName().toString().startsWith("m.backup-")).toList();
        }
        assertEquals(1, backups.size(), backups.toString());
        assertEquals(before, snapshot(backups.get(0)), "the old store, byte for byte");
        assertEquals(Set.of("c"), new ApplicationSpacesModuleFileReader().read(dir.resolve("m"))
                .getApplicationSpace("lift").getTrajectorySetIDs());
    }

    @Test
    void replaceReplacesTheStoreOnlyWhenNamed() throws Exception {
        storeStoppedCleanly();
        Map<String, String> p = writer("learned");
        p.put("ExistingWriterLocation", "replace");
        ApplicationSpacesModule m = new ApplicationSpacesModule(ParameterProvider.of(p));
        m.addTrajectorySet("lift", TestSets.of("c", 2, 10));
        m.stopModule();
        assertEquals(Set.of("c"), new ApplicationSpacesModuleFileReader().read(dir.resolve("m"))
                .getApplicationSpace("lift").getTrajectorySetIDs());
        Map<String, String> bad = writer("learned");
        bad.put("ExistingWriterLocation", "overwrite");
        ParameterException e = assertThrows(ParameterException.class, () -> new ApplicationSpacesModule(ParameterProvider.of(bad)));
        assertEquals("ExistingWriterLocation", e.getParameter());
    }

    @Test
    void resumeStartsEmptyTheFirstTimeAndContinuesTheStoreAfter() throws Exception {
        Map<String, String> p = writer("learned");
        p.put("ExistingWriterLocation", "resume");
        ApplicationSpacesModule first = new ApplicationSpacesModule(ParameterProvider.of(p));
        assertEquals(0, first.getApplicationSpaceIDs().size(), "nothing stored yet: a new, empty module");
        first.addTrajectorySet("lift", TestSets.of("a", 2, 10));
        first.stopModule();
        TreeMap<String, String> before = snapshot(dir.resolve("m"));

        ApplicationSpacesModule again = new ApplicationSpacesModule(ParameterProvider.of(p));
        assertEquals(Set.of("a"), again.getTrajectorySetIDs("lift"), "the stored module, continued");
        assertEquals(before, snapshot(dir.resolve("m")), "starting replaced nothing");
        again.addTrajectorySet("lift", TestSets.of("b", 2, 10));
        again.stopModule();
        assertEquals(Set.of("a", "b"), new ApplicationSpacesModuleFileReader().read(dir.resolve("m"))
                .getApplicationSpace("lift").getTrajectorySetIDs());
        try (Stream<Path> s = Files.list(dir)) {
            assertEquals(List.of(), s.filter(f -> f.getFileName().toString().startsWith("m.backup-")).toList());
        }

        // resume continues the writer's store in place of a new module: not with a reader
        Map<String, String> withReader = writer(null);
        withReader.putAll(Map.of("ModuleLocationReader", dir.resolve("m").toString(), "MediatypeReader", "filesystem",
                "ApplicationSpacesModuleReaderPackage", "DEFAULT", "ExistingWriterLocation", "resume"));
        ParameterException e = assertThrows(ParameterException.class,
                () -> new ApplicationSpacesModule(ParameterProvider.of(withReader)));
        assertEquals("ExistingWriterLocation", e.getParameter());
        assertTrue(e.getMessage().contains("goes with ID"), e.getMessage());
    }

    @Test
    void concurrentDurableAddsAreAllStoredAndAddsOfOneSetKeepTheirOrder() throws Exception {
        ApplicationSpacesModule m = new ApplicationSpacesModule(ParameterProvider.of(writer("learned")));
        int clients = 8;
        int each = 25;
        java.util.concurrent.ExecutorService pool = java.util.concurrent.Executors.newFixedThreadPool(clients);
        List<java.util.concurrent.Future<?>> done = new java.util.ArrayList<>();
        for (int c = 0; c < clients; c++) {
            int client = c;
            done.add(pool.submit(() -> {
                for (int i = 0; i < each; i++) {
                    m.addTrajectorySet("lift", TestSets.of("c" + client + "-" + i, 2, 10));
                    // every client also replaces one shared set, each time with its own content
                    m.addTrajectorySet("lift", TestSets.of("shared", 1 + client % 3, 5 + i));
                }
                return null;
            }));
        }
        for (java.util.concurrent.Future<?> f : done) {
            f.get();
        }
        pool.shutdown();
        ApplicationSpace stored = new ApplicationSpacesModuleFileReader().read(dir.resolve("m")).getApplicationSpace("lift");
        assertEquals(clients * each + 1, stored.size());
        for (int c = 0; c < clients; c++) {
            for (int i = 0; i < each; i++) {
                String id = "c" + c + "-" + i;
                assertEquals(TestSets.of(id, 2, 10), stored.getTrajectorySet(id), id);
            }
        }
        assertEquals(m.getTrajectorySet("lift", "shared"), stored.getTrajectorySet("shared"),
                "the stored version of a set replaced concurrently is the one the module holds");
        m.close();
    }
}
