package macs.ofai.learning.io.applicationSpacesModule;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.ApplicationSpacesModule;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.io.IoTestData;
import macs.ofai.learning.io.MediaType;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.TestPartitioner;
import macs.ofai.learning.io.Xmllint;
import macs.ofai.learning.io.applicationSpace.ApplicationSpaceFileReader;
import macs.ofai.learning.io.applicationSpace.ApplicationSpaceFileWriter;
import macs.ofai.learning.io.applicationSpace.ApplicationSpaceReaderFactory;
import macs.ofai.learning.io.applicationSpace.ApplicationSpaceWriterFactory;

/** Whole modules written and read back equal, in the layout of DESIGN 3, mirrored on rewrite. */
class ApplicationSpacesModuleRoundTripTest {
    private final ApplicationSpacesModuleWriter writer = new ApplicationSpacesModuleFileWriter();
    private final ApplicationSpacesModuleReader reader = new ApplicationSpacesModuleFileReader();

    @Test
    void wholeModuleRoundTrips(@TempDir Path dir) throws Exception {
        ApplicationSpacesModule m = IoTestData.sampleModule();
        Path folder = dir.resolve("sample");
        writer.write(m, folder.toString());
        ApplicationSpacesModule back = reader.read(folder.toString());
        assertEquals(m.getApplicationSpaceIDs(), back.getApplicationSpaceIDs());
        for (ApplicationSpace s : m.getApplicationSpaces()) {
            ApplicationSpace b = back.getApplicationSpace(s.getID());
            assertEquals(s.getTrajectorySetIDs(), b.getTrajectorySetIDs(), s.getID());
            for (TrajectorySet set : s.getTrajectorySets()) {
                assertEquals(set, b.getTrajectorySet(set.getID()), s.getID() + " / " + set.getID());
            }
            assertEquals(s.getPartitioners(), b.getPartitioners(), s.getID());
            assertEquals(s, b);
        }
        assertEquals(m, back);
        assertEquals("sample", back.getID());
        TrajectorySet ts00 = back.getApplicationSpace("Action A").getTrajectorySet("ts00");
        assertEquals(20, ts00.getBeginOfApplication(), "the set's markers come from its trajectories");
        assertEquals(40, ts00.getEndOfApplication());
    }

    @Test
    void layoutIsTheDesignsAndNothingEscapes(@TempDir Path dir) throws Exception {
        ApplicationSpacesModule m = IoTestData.sampleModule();
        Path folder = dir.resolve("module");
        writer.write(m, folder.toString());
        assertTrue(Files.isRegularFile(folder.resolve("Action A/ts00/Channel A/trajectory.xml")));
        assertTrue(Files.isRegularFile(folder.resolve("Action A/ts03/Index Channel/trajectory.xml")));
        assertTrue(Files.isRegularFile(folder.resolve("Action A/partitioners/PartitioningModule.xml")));
        assertTrue(Files.isRegularFile(folder.resolve("Action A/partitioners/second%2Fone ...xml")));
        // The set named "partitioners" is not the partitioners folder.
        assertTrue(Files.isDirectory(folder.resolve("space partitioners/%70artitioners/partitioners/")));
        assertTrue(Files.isDirectory(folder.resolve("space EVENTCHARACTERISERS/%45VENTCHARACTERISERS")));
        assertTrue(Files.isDirectory(folder.resolve("space a%2Fb/a%2Fb/a%2Fb")));
        assertTrue(Files.isDirectory(folder.resolve("space ../%2E.")));
        assertTrue(Files.isDirectory(folder.resolve("%2E.%2F..%2Foutside/%2E.%2Fescape")));
        // Everything written lies inside the module folder, and the only files are ours.
        try (Stream<Path> all = Files.walk(dir)) {
            for (Path p : all.toList()) {
                assertTrue(p.normalize().startsWith(dir), p.toString());
                if (Files.isRegularFile(p)) {
                    String n = p.getFileName().toString();
                    assertTrue(n.equals("trajectory.xml") || p.getParent().getFileName().toString().equals("partitioners")
                            || n.equals(ApplicationSpacesModuleFileWriter.MARKER), p.toString());
                }
            }
        }
        try (Stream<Path> top = Files.list(dir)) {
            assertEquals(List.of(folder), top.toList(), "nothing beside the module folder");
        }
    }

    @Test
    void everyWrittenTrajectoryIsValidForXmllint(@TempDir Path dir) throws Exception {
        Xmllint.require();
        Path folder = dir.resolve("module");
        writer.write(IoTestData.sampleModule(), folder.toString());
        List<Path> files = new ArrayList<>();
        try (Stream<Path> all = Files.walk(folder)) {
            all.filter(p -> p.getFileName().toString().equals("trajectory.xml")).forEach(files::add);
        }
        assertTrue(files.size() > 50, "files: " + files.size());
        Xmllint.Result r = Xmllint.valid(files);
        assertEquals(0, r.exit(), r.output());
    }

    @Test
    void rewritingMirrorsTheModule(@TempDir Path dir) throws Exception {
        Path folder = dir.resolve("module");
        ApplicationSpacesModule m = IoTestData.sampleModule();
        writer.write(m, folder.toString());

        ApplicationSpace a = m.getApplicationSpace("Action A");
        a.removeTrajectorySet("ts01");
        a.addTrajectorySet(IoTestData.set("ts09", IoTestData.everyType(9000), 9020L, 9040L));
        a.addTrajectorySet(IoTestData.set("ts00", List.of(IoTestData.doubles("Channel A", 0, 7, 99)), null, null));
        ApplicationSpace fresh = new ApplicationSpace("a partitioner only");
        fresh.addTrajectorySet(IoTestData.set("only", List.of(IoTestData.doubles("c", 0, 3, 5)), null, null));
        fresh.addPartitioner("p", new TestPartitioner(Part.COMPLETE, "n", List.of(Set.of("only"))));
        m.addApplicationSpace(fresh);
        m.removeApplicationSpace("space a/b");
        ApplicationSpace renamed = m.getApplicationSpace("Action A");
        renamed.addPartitioner("PartitioningModule", new TestPartitioner(Part.POST, "second version",
                List.of(Set.of("ts00", "ts09"))));
        TestPartitioner removedOne = (TestPartitioner) renamed.getPartitioner("second/one ..");
        assertNotNull(removedOne);
        ApplicationSpace copy = new ApplicationSpace("Action A");
        renamed.getTrajectorySets().forEach(copy::addTrajectorySet);
        copy.addPartitioner("PartitioningModule", renamed.getPartitioner("PartitioningModule"));
        m.addApplicationSpace(copy); // drops "second/one .."

        writer.write(m, folder.toString());
        ApplicationSpacesModule back = reader.read(folder.toString());
        assertEquals(m, back);
        assertFalse(Files.exists(folder.resolve("Action A/ts01")));
        assertFalse(Files.exists(folder.resolve("space a%2Fb")));
        assertFalse(Files.exists(folder.resolve("Action A/partitioners/second%2Fone ...xml")));
        assertNull(back.getApplicationSpace("Action A").getPartitioner("second/one .."));
        assertEquals(7, back.getApplicationSpace("Action A").getTrajectorySet("ts00").getTrajectory("Channel A").size());
        try (Stream<Path> all = Files.walk(folder)) {
            assertTrue(all.noneMatch(p -> p.getFileName().toString().matches("\\..+\\.(new|old|del|tmp)-[0-9a-f]{16}")),
                    "no working folders left");
        }
    }

    @Test
    void unchangedSetsAreLeftAndDamagedOnesRewritten(@TempDir Path dir) throws Exception {
        Path folder = dir.resolve("module");
        ApplicationSpacesModule m = IoTestData.sampleModule();
        writer.write(m, folder.toString());
        Path ts02 = folder.resolve("Action A/ts02");
        Object before = Files.readAttributes(ts02, java.nio.file.attribute.BasicFileAttributes.class).fileKey();
        Path blob = folder.resolve("Action A/ts01/Blob/trajectory.xml");
        Files.writeString(blob, Files.readString(blob).substring(0, 100));
        assertThrows(StorageException.class, () -> reader.read(folder.toString()));

        writer.write(m, folder.toString());
        assertEquals(m, reader.read(folder.toString()), "the damaged set was rewritten");
        assertEquals(before, Files.readAttributes(ts02, java.nio.file.attribute.BasicFileAttributes.class).fileKey(),
                "an unchanged set folder is left as it is");
    }

    @Test
    void oneSpaceAndOneSetAtATime(@TempDir Path dir) throws Exception {
        Path folder = dir.resolve("incremental");
        ApplicationSpacesModule expected = new ApplicationSpacesModule("incremental");
        for (int i = 0; i < 5; i++) {
            TrajectorySet s = IoTestData.set("trial " + i, IoTestData.everyType(100L * i), 100L * i + 15, 100L * i + 35);
            writer.writeTrajectorySet("lift", s, folder.toString());
            expected.getOrCreateApplicationSpace("lift").addTrajectorySet(s);
            assertEquals(expected, reader.read(folder.toString()), "after set " + i);
        }
        TrajectorySet replaced = IoTestData.set("trial 2", List.of(IoTestData.doubles("only", 0, 4, 1)), null, null);
        writer.writeTrajectorySet("lift", replaced, folder.toString());
        expected.getApplicationSpace("lift").addTrajectorySet(replaced);
        assertEquals(expected, reader.read(folder.toString()));

        assertTrue(writer.removeTrajectorySet("lift", "trial 3", folder.toString()));
        assertFalse(writer.removeTrajectorySet("lift", "trial 3", folder.toString()));
        expected.getApplicationSpace("lift").removeTrajectorySet("trial 3");
        assertEquals(expected, reader.read(folder.toString()));

        ApplicationSpace lift = expected.getApplicationSpace("lift");
        lift.addPartitioner("PartitioningModule", new TestPartitioner(Part.POST, "x",
                List.of(Set.of("trial 0", "trial 1"), Set.of("trial 2"))));
        writer.writeApplicationSpace(lift, folder.toString());
        ApplicationSpace other = new ApplicationSpace("push");
        writer.writeApplicationSpace(other, folder.toString());
        expected.addApplicationSpace(other);
        assertEquals(expected, reader.read(folder.toString()));
        assertEquals(lift, reader.readApplicationSpace("lift", folder.toString()));
    }

    @Test
    void theSpaceLevelWriterAndReaderAndTheirFactories(@TempDir Path dir) throws Exception {
        ApplicationSpace s = IoTestData.sampleModule().getApplicationSpace("Action A");
        Path folder = dir.resolve("Action A");
        assertInstanceOf(ApplicationSpaceFileWriter.class, ApplicationSpaceWriterFactory.getWriter("filesystem"))
                .write(s, folder.toString());
        ApplicationSpace back = assertInstanceOf(ApplicationSpaceFileReader.class,
                ApplicationSpaceReaderFactory.getReader("filesystem", "DEFAULT")).read(folder.toString());
        assertEquals(s, back);
        assertEquals("Action A", back.getID());
    }

    @Test
    void moduleFactoriesSelectByMediumAndPackage() throws Exception {
        assertInstanceOf(ApplicationSpacesModuleFileWriter.class,
                ApplicationSpacesModuleWriterFactory.getWriter(MediaType.FILESYSTEM, MediaType.DEFAULT_PACKAGE));
        assertInstanceOf(ApplicationSpacesModuleFileReader.class,
                ApplicationSpacesModuleReaderFactory.getReader("filesystem", "macs.ofai.learning.io.applicationSpacesModule"));
        assertInstanceOf(ApplicationSpacesModuleFileReader.class, ApplicationSpacesModuleReaderFactory.getReader(null, null));
        StorageException e = assertThrows(StorageException.class,
                () -> ApplicationSpacesModuleReaderFactory.getReader("filesystem", "org.example.db"));
        assertTrue(e.getMessage().contains("ApplicationSpacesModuleReaderPackage 'org.example.db'"), e.getMessage());
        e = assertThrows(StorageException.class, () -> ApplicationSpacesModuleWriterFactory.getWriter("hibernate", "DEFAULT"));
        assertTrue(e.getMessage().contains("MediatypeWriter 'hibernate'"), e.getMessage());
    }
}
