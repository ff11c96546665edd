package macs.ofai.learning.modules;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.Map;
import java.util.Set;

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

        ApplicationSpacesModule fresh = new ApplicationSpacesModule(ParameterProvider.of(writer("learned")));
        assertEquals(Set.of(), fresh.getApplicationSpaceIDs(), "after a clean stop, ID means a new module");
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
}
