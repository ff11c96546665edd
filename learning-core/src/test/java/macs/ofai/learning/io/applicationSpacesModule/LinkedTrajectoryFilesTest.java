package macs.ofai.learning.io.applicationSpacesModule;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.nio.file.attribute.BasicFileAttributes;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.ApplicationSpacesModule;
import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.io.IoTestData;
import macs.ofai.learning.io.trajectory.GenericTrajectoryXMLFileWriter;

/**
 * A whole module written from one just read shares the unchanged trajectory files with the source
 * (hard links, the same inode), reads back equal, and keeps its content when a source file is
 * later replaced — because no writer ever changes a stored file in place: every replacement gives
 * the name a new inode. What changed in memory, or on disk since it was read, is written anew; so
 * is everything on another file system.
 */
class LinkedTrajectoryFilesTest {
    private final ApplicationSpacesModuleFileReader reader = new ApplicationSpacesModuleFileReader();
    private final ApplicationSpacesModuleFileWriter writer = new ApplicationSpacesModuleFileWriter();

    /** The file key (device and inode) of every trajectory file below {@code module}, by relative path. */
    static Map<String, Object> inodes(Path module) throws IOException {
        Map<String, Object> m = new HashMap<>();
        try (Stream<Path> s = Files.walk(module)) {
            for (Path p : s.filter(f -> f.getFileName().toString().equals("trajectory.xml")).toList()) {
                m.put(module.relativize(p).toString(), Files.readAttributes(p, BasicFileAttributes.class,
                        LinkOption.NOFOLLOW_LINKS).fileKey());
            }
        }
        return m;
    }

    private Path source(Path dir) throws IOException {
        Path source = dir.resolve("m");
        writer.write(IoTestData.sampleModule(), source);
        return source;
    }

    @Test
    void aModuleWrittenFromOneJustReadLinksEveryFileAndReadsBackEqual(@TempDir Path dir) throws Exception {
        Path source = source(dir);
        ApplicationSpacesModule read = reader.read(source);
        Path copy = dir.resolve("m_new");
        writer.writeWhole(read, copy, ExistingModule.REFUSE);
        Map<String, Object> a = inodes(source);
        Map<String, Object> b = inodes(copy);
        assertEquals(a.keySet(), b.keySet());
        assertEquals(a, b, "every trajectory file is the source's own inode");
        assertEquals(List.copyOf(read.getApplicationSpaces()), List.copyOf(reader.read(copy).getApplicationSpaces()));
    }

    @Test
    void theLinkedModuleSurvivesALaterAtomicReplaceOfASourceFile(@TempDir Path dir) throws Exception {
        Path source = source(dir);
        ApplicationSpacesModule read = reader.read(source);
        Path copy = dir.resolve("m_new");
        writer.writeWhole(read, copy, ExistingModule.REFUSE);
        List<ApplicationSpace> before = List.copyOf(reader.read(copy).getApplicationSpaces());

        // replace one file of the source by the trajectory writer (atomic replace) ...
        Path file = source.resolve("Action A/ts01/Channel A/trajectory.xml");
        Object oldInode = Files.readAttributes(file, BasicFileAttributes.class).fileKey();
        GenericTrajectory<Double> changed = IoTestData.doubles("Channel A", 0, 20, 99);
        TrajectorySet ts01 = read.getApplicationSpace("Action A").getTrajectorySet("ts01");
        changed.setBeginOfApplication(ts01.getBeginOfApplication());
        changed.setEndOfApplication(ts01.getEndOfApplication());
        new GenericTrajectoryXMLFileWriter().writeFile(changed, file);
        assertNotEquals(oldInode, Files.readAttributes(file, BasicFileAttributes.class).fileKey(),
                "an atomic replace gives the name a new inode");
        // ... and a whole set through the module writer
        TrajectorySet other = IoTestData.set("ts02", List.of(IoTestData.doubles("Channel A", 0, 7, 5)), null, null);
        writer.writeTrajectorySet("Action A", other, source);

        assertEquals(before, List.copyOf(reader.read(copy).getApplicationSpaces()),
                "the linked module holds what it held");
        ApplicationSpace now = reader.read(source).getApplicationSpace("Action A");
        assertEquals(changed, now.getTrajectorySet("ts01").getTrajectory("Channel A"));
        assertEquals(other, now.getTrajectorySet("ts02"));
    }

    @Test
    void whatChangedInMemoryOrOnDiskSinceReadingIsWrittenAnew(@TempDir Path dir) throws Exception {
        Path source = source(dir);
        ApplicationSpacesModule read = reader.read(source);
        ApplicationSpace space = read.getApplicationSpace("Action A");
        // changed in memory: a sample added
        GenericTrajectory<?> inMemory = space.getTrajectorySet("ts00").getTrajectory("Channel A");
        ((GenericTrajectory<Double>) inMemory).addDouble(inMemory.getAbsoluteEnd() + 1000, 42.0);
        // changed on disk after reading: the file replaced under the reader's feet
        Path replaced = source.resolve("Action A/ts03/Channel A/trajectory.xml");
        new GenericTrajectoryXMLFileWriter().writeFile(IoTestData.doubles("Channel A", 0, 3, 7), replaced);

        Path copy = dir.resolve("m_new");
        writer.writeWhole(read, copy, ExistingModule.REFUSE);
        Map<String, Object> a = inodes(source);
        Map<String, Object> b = inodes(copy);
        assertNotEquals(a.get("Action A/ts00/Channel A/trajectory.xml"), b.get("Action A/ts00/Channel A/trajectory.xml"));
        assertNotEquals(a.get("Action A/ts03/Channel A/trajectory.xml"), b.get("Action A/ts03/Channel A/trajectory.xml"));
        assertEquals(a.get("Action A/ts01/Channel A/trajectory.xml"), b.get("Action A/ts01/Channel A/trajectory.xml"));
        assertEquals(List.copyOf(read.getApplicationSpaces()), List.copyOf(reader.read(copy).getApplicationSpaces()),
                "the module as it is in memory");
    }

    @Test
    void onAnotherFileSystemEveryFileIsWrittenAnew(@TempDir Path dir) throws Exception {
        Path shm = Path.of("/dev/shm");
        assumeTrue(Files.isDirectory(shm) && Files.isWritable(shm), "no /dev/shm (a tmpfs) to write to");
        Object devTmp = Files.getFileStore(dir);
        assumeTrue(!devTmp.equals(Files.getFileStore(shm)), "the temporary folder is itself on /dev/shm's file system");
        Path source = source(dir);
        ApplicationSpacesModule read = reader.read(source);
        Path elsewhere = Files.createTempDirectory(shm, "linked-test");
        try {
            Path copy = elsewhere.resolve("m_new");
            writer.writeWhole(read, copy, ExistingModule.REFUSE);
            Map<String, Object> a = inodes(source);
            Map<String, Object> b = inodes(copy);
            for (Map.Entry<String, Object> e : b.entrySet()) {
                assertNotNull(a.get(e.getKey()));
                assertNotEquals(a.get(e.getKey()), e.getValue(), e.getKey());
            }
            assertEquals(List.copyOf(read.getApplicationSpaces()), List.copyOf(reader.read(copy).getApplicationSpaces()));
        } finally {
            try (Stream<Path> s = Files.walk(elsewhere)) {
                for (Path p : s.sorted(java.util.Comparator.reverseOrder()).toList()) {
                    Files.delete(p);
                }
            }
        }
    }
}
