package macs.ofai.learning.io.applicationSpacesModule;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.TreeMap;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.ApplicationSpacesModule;
import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.data.types.DataTypeRegistry;
import macs.ofai.learning.io.IoTestData;
import macs.ofai.learning.io.LossyValue;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.TestPartitioner;
import macs.ofai.learning.io.trajectory.GenericTrajectoryXMLFileReader;
import macs.ofai.learning.io.trajectory.GenericTrajectoryXMLFileWriter;
import macs.ofai.learning.partitioning.Partitioner;

/**
 * Failed writes leave the stored module intact; bad or missing input is a clear error naming the
 * folder, file and line.
 */
class ApplicationSpacesModuleFailureTest {
    private final ApplicationSpacesModuleFileWriter writer = new ApplicationSpacesModuleFileWriter();
    private final ApplicationSpacesModuleFileReader reader = new ApplicationSpacesModuleFileReader();

    /** Every file below {@code folder} with its bytes, to prove nothing changed. */
    private static TreeMap<String, String> snapshot(Path folder) throws IOException {
        return IoTestData.snapshot(folder);
    }

    private static ApplicationSpacesModule stored(Path folder) throws IOException {
        ApplicationSpacesModule m = IoTestData.sampleModule();
        new ApplicationSpacesModuleFileWriter().write(m, folder);
        return m;
    }

    /** The sample module plus one more set in "Action A" holding {@code bad}. */
    private static ApplicationSpacesModule withBadTrajectory(GenericTrajectory<?> bad) {
        ApplicationSpacesModule next = IoTestData.sampleModule();
        ApplicationSpace a = next.getApplicationSpace("Action A");
        a.removeTrajectorySet("ts00");
        a.addTrajectorySet(IoTestData.set("ts99", List.of(IoTestData.doubles("fine", 0, 5, 1)), null, null));
        a.addTrajectorySet(IoTestData.set("tsBad", List.of(IoTestData.doubles("good", 0, 5, 1), bad), null, null));
        next.addApplicationSpace(new ApplicationSpace("new space"));
        return next;
    }

    @Test
    void aDatumThatDoesNotReadBackLeavesTheStoredModuleIntact(@TempDir Path dir) throws Exception {
        DataTypeRegistry registry = IoTestData.registryWith(dir, LossyValue.Provider.class);
        ApplicationSpacesModuleFileWriter lossyWriter = new ApplicationSpacesModuleFileWriter(
                new GenericTrajectoryXMLFileWriter(registry), true);
        Path folder = dir.resolve("module");
        ApplicationSpacesModule before = stored(folder);
        TreeMap<String, String> files = snapshot(folder);

        GenericTrajectory<LossyValue> lossy = IoTestData.of("lossy", LossyValue.class, 0,
                List.of(new LossyValue(1.0), new LossyValue(1.25)));
        StorageException e = assertThrows(StorageException.class,
                () -> lossyWriter.write(withBadTrajectory(lossy), folder));
        assertTrue(e.getMessage().contains("'1.3'") && e.getMessage().contains("sample 1"), e.getMessage());
        assertTrue(e.getFile().contains("lossy"), e.getFile());
        assertEquals(files, snapshot(folder), "not one byte changed, no leftover");
        assertEquals(before, reader.read(folder));
        try (Stream<Path> top = Files.list(dir)) {
            assertEquals(2, top.count(), "module folder and the scratch provider list only");
        }

        // The same through the incremental API: nothing appears.
        TrajectorySet badSet = IoTestData.set("incoming", List.of(lossy), null, null);
        assertThrows(StorageException.class, () -> lossyWriter.writeTrajectorySet("Action A", badSet, folder));
        assertEquals(files, snapshot(folder));
    }

    @Test
    void aStringXmlCannotHoldLeavesTheStoredModuleIntact(@TempDir Path dir) throws Exception {
        Path folder = dir.resolve("module");
        ApplicationSpacesModule before = stored(folder);
        TreeMap<String, String> files = snapshot(folder);
        GenericTrajectory<String> bad = IoTestData.of("control", String.class, 0, List.of("ok", "bell \u0007"));
        StorageException e = assertThrows(StorageException.class, () -> writer.write(withBadTrajectory(bad), folder));
        assertTrue(e.getMessage().contains("U+0007") && e.getMessage().contains("sample 1"), e.getMessage());
        assertEquals(files, snapshot(folder));
        assertEquals(before, reader.read(folder));
    }

    @Test
    void anUnregisteredPartitionerLeavesTheStoredModuleIntact(@TempDir Path dir) throws Exception {
        Path folder = dir.resolve("module");
        ApplicationSpacesModule before = stored(folder);
        TreeMap<String, String> files = snapshot(folder);
        ApplicationSpacesModule next = IoTestData.sampleModule();
        next.getApplicationSpace("Action A").addPartitioner("anonymous", new UnstorablePartitioner());
        StorageException e = assertThrows(StorageException.class, () -> writer.write(next, folder));
        assertTrue(e.getMessage().contains("no PartitionerWriter for " + UnstorablePartitioner.class.getName()),
                e.getMessage());
        assertEquals(files, snapshot(folder));
        assertEquals(before, reader.read(folder));
    }

    @Test
    void anIoErrorWhileStagingLeavesTheStoredModuleIntact(@TempDir Path dir) throws Exception {
        // Root ignores permissions, so the fault is injected as a file where a folder must be made.
        Path folder = dir.resolve("module");
        ApplicationSpacesModule before = IoTestData.sampleModule();
        ApplicationSpace noPartitioners = new ApplicationSpace("Action A");
        before.getApplicationSpace("Action A").getTrajectorySets().forEach(noPartitioners::addTrajectorySet);
        before.addApplicationSpace(noPartitioners);
        writer.write(before, folder);
        Files.writeString(folder.resolve("Action A/partitioners"), "in the way");
        TreeMap<String, String> files = snapshot(folder);
        ApplicationSpacesModule next = withBadTrajectory(IoTestData.doubles("fine too", 0, 3, 3));
        StorageException e = assertThrows(StorageException.class, () -> writer.write(next, folder));
        assertTrue(e.getMessage().contains("partitioners") && e.getMessage().contains("is not a folder"), e.getMessage());
        assertEquals(files, snapshot(folder));
        assertEquals(before, reader.read(folder));
    }

    @Test
    void aReadOnlyFolderLeavesTheStoredModuleIntact(@TempDir Path dir) throws Exception {
        Path folder = dir.resolve("module");
        ApplicationSpacesModule before = stored(folder);
        Path space = folder.resolve("Action A");
        Files.setPosixFilePermissions(space, PosixFilePermissions.fromString("r-xr-xr-x"));
        try {
            assumeTrue(!Files.isWritable(space), "running as root: permissions are not enforced"
                    + " (the I/O fault is injected differently in anIoErrorWhileStagingLeavesTheStoredModuleIntact)");
            TreeMap<String, String> files = snapshot(folder);
            assertThrows(StorageException.class,
                    () -> writer.write(withBadTrajectory(IoTestData.doubles("x", 0, 3, 3)), folder));
            assertEquals(files, snapshot(folder));
            assertEquals(before, reader.read(folder));
        } finally {
            Files.setPosixFilePermissions(space, PosixFilePermissions.fromString("rwxr-xr-x"));
        }
    }

    @Test
    void idsCannotEscapeTheirFolder(@TempDir Path dir) throws Exception {
        Path folder = dir.resolve("m").resolve("module");
        List<String> ids = List.of("../../../escaped", "/etc/passwd", "..", ".", "a/../../b", "..\\..\\win");
        for (String id : ids) {
            TrajectorySet s = IoTestData.set(id, List.of(IoTestData.doubles(id, 0, 3, 1)), null, null);
            writer.writeTrajectorySet(id, s, folder);
        }
        ApplicationSpacesModule back = reader.read(folder);
        assertEquals(Set.copyOf(ids), back.getApplicationSpaceIDs());
        for (String id : ids) {
            assertEquals(Set.of(id), back.getApplicationSpace(id).getTrajectorySetIDs());
            assertEquals(Set.of(id), back.getApplicationSpace(id).getTrajectorySet(id).getTrajectoryIDs());
        }
        try (Stream<Path> all = Files.walk(dir)) {
            for (Path p : all.toList()) {
                assertTrue(p.equals(dir) || p.equals(dir.resolve("m")) || p.startsWith(folder), "escaped: " + p);
                assertTrue(p.getNameCount() - folder.getNameCount() <= 4, "too deep: " + p);
            }
        }
    }

    @Test
    void aFailedFreshWriteLeavesNothingAndNamesTheFinalPath(@TempDir Path dir) throws Exception {
        Path folder = dir.resolve("fresh");
        GenericTrajectory<String> bad = IoTestData.of("control", String.class, 0, List.of("nul \u0000"));
        StorageException e = assertThrows(StorageException.class, () -> writer.write(withBadTrajectory(bad), folder));
        assertEquals(folder.resolve("Action A/tsBad/control/trajectory.xml").toString(), e.getFile());
        try (Stream<Path> top = Files.list(dir)) {
            assertEquals(0, top.count(), "nothing left behind");
        }
    }

    @Test
    void tooLongAnIdIsRefusedBeforeWriting(@TempDir Path dir) throws Exception {
        Path folder = dir.resolve("module");
        ApplicationSpacesModule m = new ApplicationSpacesModule("m");
        ApplicationSpace s = new ApplicationSpace("s");
        s.addTrajectorySet(IoTestData.set("ok", List.of(IoTestData.doubles("c", 0, 3, 1)), null, null));
        // a valid ID (71 bytes) whose folder name is too long (every '/' takes three bytes encoded)
        s.addTrajectorySet(IoTestData.set("/".repeat(70) + "x", List.of(IoTestData.doubles("c", 0, 3, 1)), null, null));
        m.addApplicationSpace(s);
        StorageException e = assertThrows(StorageException.class, () -> writer.write(m, folder));
        assertTrue(e.getMessage().contains("too long"), e.getMessage());
        assertFalse(Files.exists(folder));
        try (Stream<Path> top = Files.list(dir)) {
            assertEquals(0, top.count());
        }
    }

    @Test
    void refusesToMirrorIntoAFolderThatIsNoModule(@TempDir Path dir) throws Exception {
        Path home = dir.resolve("home");
        Files.createDirectories(home.resolve("Documents"));
        Files.writeString(home.resolve("notes.txt"), "precious");
        StorageException e = assertThrows(StorageException.class, () -> writer.write(IoTestData.sampleModule(), home));
        assertTrue(e.getMessage().contains("refusing"), e.getMessage());
        assertTrue(Files.isDirectory(home.resolve("Documents")));
        assertEquals("precious", Files.readString(home.resolve("notes.txt")));
    }

    @Test
    void missingModuleOrSpaceIsNamed(@TempDir Path dir) throws Exception {
        Path missing = dir.resolve("no such module");
        StorageException e = assertThrows(StorageException.class, () -> reader.read(missing.toString()));
        assertEquals(missing.toString(), e.getFile());
        assertTrue(e.getMessage().contains("does not exist"), e.getMessage());
        Path folder = dir.resolve("module");
        stored(folder);
        e = assertThrows(StorageException.class, () -> reader.readApplicationSpace("Action B", folder.toString()));
        assertTrue(e.getMessage().contains("ApplicationSpace 'Action B' does not exist"), e.getMessage());
        Files.writeString(dir.resolve("a file"), "x");
        e = assertThrows(StorageException.class, () -> reader.read(dir.resolve("a file")));
        assertTrue(e.getMessage().contains("is not a folder"), e.getMessage());
    }

    @Test
    void badContentInsideAModuleNamesFileAndLine(@TempDir Path dir) throws Exception {
        Path folder = dir.resolve("module");
        stored(folder);
        Path file = folder.resolve("Action A/ts02/Channel A/trajectory.xml");
        List<String> lines = new ArrayList<>(Files.readAllLines(file));
        lines.set(12, lines.get(12).replaceFirst("<Data>[^<]*</Data>", "<Data>NaN</Data>"));
        Files.write(file, lines);
        StorageException e = assertThrows(StorageException.class, () -> reader.read(folder));
        assertEquals(file.toString(), e.getFile());
        assertEquals(13, e.getLine(), e.getMessage());
        assertTrue(e.getMessage().contains("NaN"), e.getMessage());

        stored(dir.resolve("m2"));
        Path traj = dir.resolve("m2/Action A/ts01/Blob/trajectory.xml");
        Files.delete(traj);
        e = assertThrows(StorageException.class, () -> reader.read(dir.resolve("m2")));
        assertTrue(e.getMessage().contains("holds no trajectory.xml"), e.getMessage());
        assertEquals(traj.toString(), e.getFile());

        // a folder whose name is no ID's is passed over (PoisonFolderNamesTest), never a refusal to read
        stored(dir.resolve("m3"));
        Files.createDirectories(dir.resolve("m3/Action A/bad%zzname"));
        stored(dir.resolve("m4"));
        assertEquals(reader.read(dir.resolve("m4")).getApplicationSpace("Action A").getTrajectorySetIDs(),
                reader.read(dir.resolve("m3")).getApplicationSpace("Action A").getTrajectorySetIDs());
    }

    @Test
    void storedPartitionersAreCheckedAgainstTheSpace(@TempDir Path dir) throws Exception {
        Path folder = dir.resolve("module");
        stored(folder);
        Path p = folder.resolve("Action A/partitioners/PartitioningModule.xml");
        String xml = Files.readString(p);
        Files.writeString(p, xml.replace("<TrajectorySet>ts03</TrajectorySet>", "<TrajectorySet>ts77</TrajectorySet>"));
        StorageException e = assertThrows(StorageException.class, () -> reader.read(folder));
        assertEquals(p.toString(), e.getFile());
        assertTrue(e.getLine() > 1 && e.getMessage().contains("'ts77' is not in ApplicationSpace 'Action A'"), e.getMessage());

        Files.writeString(p, xml.replace(TestPartitioner.class.getName(), "java.lang.Runtime"));
        e = assertThrows(StorageException.class, () -> reader.read(folder));
        assertTrue(e.getMessage().contains("no PartitionerReader is registered for class 'java.lang.Runtime'"), e.getMessage());
        assertEquals(2, e.getLine());

        Files.writeString(p, "<?xml version=\"1.0\"?>\n<!DOCTYPE Partitioner [<!ENTITY a \"b\">]>\n" + xml.substring(xml.indexOf("<Partitioner")));
        e = assertThrows(StorageException.class, () -> reader.read(folder));
        assertTrue(e.getMessage().contains("DOCTYPE is not allowed"), e.getMessage());
    }

    @Test
    void setsWhoseTrajectoriesDisagreeAreRefused(@TempDir Path dir) throws Exception {
        Path folder = dir.resolve("module");
        stored(folder);
        Path f = folder.resolve("Action A/ts01/Blob/trajectory.xml");
        Files.writeString(f, Files.readString(f).replace("<BeginOfActionApplication>1020<", "<BeginOfActionApplication>1021<"));
        StorageException e = assertThrows(StorageException.class, () -> reader.read(folder));
        assertTrue(e.getMessage().contains("begin of application"), e.getMessage());
        assertTrue(e.getFile().contains("ts01"), e.getFile());
    }

    /** A Partitioner no writer is registered for. */
    static final class UnstorablePartitioner extends Object implements Partitioner {
        @Override
        public Part getPart() {
            return Part.POST;
        }

        @Override
        public void partition(ApplicationSpace space) {
        }

        @Override
        public int getNumberOfPartitions() {
            return 0;
        }

        @Override
        public Set<String> getMembers(int partition) {
            return Set.of();
        }

        @Override
        public List<Integer> query(TrajectorySet set) {
            return List.of();
        }

        @Override
        public double[] queryFulfilment(TrajectorySet set) {
            return new double[0];
        }

        @Override
        public Set<String> getRelevantChannels(int partition) {
            return Set.of();
        }
    }

    @Test
    void customRegistryReadsItsOwnTypesOnly(@TempDir Path dir) throws Exception {
        // A type registered only in a custom registry is unknown to the default reader.
        DataTypeRegistry registry = IoTestData.registryWith(dir, LossyValue.Provider.class);
        Path file = dir.resolve("t.xml");
        new GenericTrajectoryXMLFileWriter(registry).writeFile(IoTestData.of("v", LossyValue.class, 0,
                List.of(new LossyValue(1.5))), file);
        assertEquals(1, new GenericTrajectoryXMLFileReader(registry).readFile(file).size());
        StorageException e = assertThrows(StorageException.class, () -> new GenericTrajectoryXMLFileReader().readFile(file));
        assertTrue(e.getMessage().contains("unknown <Type> '" + LossyValue.class.getCanonicalName() + "'"), e.getMessage());
    }
}
