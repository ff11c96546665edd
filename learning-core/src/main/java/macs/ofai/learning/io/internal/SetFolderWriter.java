package macs.ofai.learning.io.internal;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.FileSystemException;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.nio.file.attribute.BasicFileAttributes;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashSet;
import java.util.List;
import java.util.Objects;
import java.util.Set;

import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.data.internal.StoredOrigins;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.trajectory.GenericTrajectoryXMLFileWriter;

/**
 * Writes one TrajectorySet into a new folder: a folder per trajectory holding its
 * {@code trajectory.xml} (the layout of {@link SpaceLayout}).
 *
 * <p>A trajectory read from a stored file and unchanged since (see
 * {@link StoredOrigins}) is not encoded and written again: its file is hard-linked from where it
 * was read, provided that file is still the one read ({@link StoredFile}). Safe because no writer
 * ever changes a stored file in place — a later atomic replace of the source gives the source's
 * name a new inode and leaves the linked one as it was. Where a link cannot be made (another file
 * system, a file system without hard links, the link limit reached) or the source has changed,
 * the file is written anew from memory. Written files and new folders are recorded in a
 * {@link Forces} for the caller to force; a linked file holds bytes already stored and is not.
 *
 * <p>Thread-safe.
 */
public final class SetFolderWriter {
    /** Whether files may be linked: the system property {@code macs.storage.links}, default true. */
    private static final boolean LINKS = !"false".equals(System.getProperty("macs.storage.links"));

    private final GenericTrajectoryXMLFileWriter trajectories;

    public SetFolderWriter(GenericTrajectoryXMLFileWriter trajectories) {
        this.trajectories = Objects.requireNonNull(trajectories, "trajectories");
    }

    /** Returns the trajectory writer. */
    public GenericTrajectoryXMLFileWriter trajectories() {
        return trajectories;
    }

    /**
     * Writes {@code set} into the folder {@code dir}, which must not exist; errors name the files
     * under {@code shownDir}, the set's final place. Every folder made and file written is
     * recorded in {@code forces} (null: nothing is to be forced).
     *
     * @throws StorageException naming the file or folder that could not be written, or the datum
     *                          that would not read back
     */
    public void write(TrajectorySet set, Path dir, Path shownDir, Forces forces) throws IOException {
        createFolder(dir, shownDir);
        for (GenericTrajectory<?> t : set.getTrajectories()) {
            String name = SpaceLayout.trajectoryFolder(t.getID());
            Path td = dir.resolve(name);
            Path shownFolder = shownDir.resolve(name);
            createFolder(td, shownFolder);
            Path file = td.resolve(SpaceLayout.TRAJECTORY_FILE);
            Path shown = shownFolder.resolve(SpaceLayout.TRAJECTORY_FILE);
            if (!link(t, file)) {
                trajectories.check(t, shown.toString());
                AtomicFiles.writeNew(file, shown, out -> trajectories.write(t, out, shown.toString()), false);
                if (forces != null) {
                    forces.file(file);
                }
            }
            if (forces != null) {
                forces.folder(td);
            }
        }
        if (forces != null) {
            forces.folder(dir);
        }
    }

    /**
     * Returns the files {@code set} is stored as — each trajectory's folder name and the bytes of
     * its {@code trajectory.xml} — after checking that each reads back; errors name the files
     * under {@code shownDir}, the set's final place.
     *
     * @throws StorageException naming the file and the datum that would not read back
     */
    public List<SetJournal.TrajectoryFile> encode(TrajectorySet set, Path shownDir) throws IOException {
        List<SetJournal.TrajectoryFile> out = new ArrayList<>(set.size());
        for (GenericTrajectory<?> t : set.getTrajectories()) {
            String name = SpaceLayout.trajectoryFolder(t.getID());
            String shown = shownDir.resolve(name).resolve(SpaceLayout.TRAJECTORY_FILE).toString();
            trajectories.check(t, shown);
            ByteArrayOutputStream bytes = new ByteArrayOutputStream(64 + 48 * t.size());
            trajectories.write(t, bytes, shown);
            out.add(new SetJournal.TrajectoryFile(name, bytes.toByteArray()));
        }
        return out;
    }

    /**
     * Writes the files {@code files} (from {@link #encode}) as a set folder into {@code dir},
     * which must not exist, recording every folder made and file written in {@code forces}.
     *
     * @throws StorageException naming the file or folder (under {@code shownDir}) that could not
     *                          be written
     */
    public static void write(List<SetJournal.TrajectoryFile> files, Path dir, Path shownDir, Forces forces)
            throws IOException {
        createFolder(dir, shownDir);
        for (SetJournal.TrajectoryFile f : files) {
            Path td = dir.resolve(f.folder());
            createFolder(td, shownDir.resolve(f.folder()));
            Path file = td.resolve(SpaceLayout.TRAJECTORY_FILE);
            AtomicFiles.writeNew(file, shownDir.resolve(f.folder()).resolve(SpaceLayout.TRAJECTORY_FILE), f.xml());
            forces.file(file);
            forces.folder(td);
        }
        forces.folder(dir);
    }

    /**
     * Makes {@code file} a hard link to the stored file {@code t} was read from, where {@code t}
     * is unchanged since and that file still is the one read; returns whether it did.
     */
    static boolean link(GenericTrajectory<?> t, Path file) throws IOException {
        if (!LINKS || !(StoredOrigins.get(t) instanceof StoredFile source)) {
            return false;
        }
        try {
            Files.createLink(file, source.path());
        } catch (FileAlreadyExistsException e) {
            throw new StorageException(file, "cannot link: already exists", e);
        } catch (FileSystemException | UnsupportedOperationException | SecurityException e) {
            // gone, another file system, no hard links there, the link limit: written anew
            return false;
        }
        // The source's name may have been given another file since it was read: the link must
        // hold the very inode that was read (same key, size and time), or the file is written anew.
        if (source.sameAs(StoredFile.attributes(file))) {
            return true;
        }
        AtomicFiles.deleteTree(file);
        return false;
    }

    /**
     * Returns whether the folder {@code dir} already stores exactly {@code set}: the same
     * trajectory folders, each file the one the trajectory was read from (unchanged since) or
     * byte for byte what would be written now. A mirroring write then leaves the folder as it is.
     */
    public boolean unchanged(TrajectorySet set, Path dir) throws IOException {
        Set<String> expected = new HashSet<>();
        for (String id : set.getTrajectoryIDs()) {
            expected.add(SpaceLayout.trajectoryFolder(id));
        }
        Set<String> present = new HashSet<>();
        for (Path p : SpaceTransaction.list(dir)) {
            String name = p.getFileName().toString();
            if (!FolderNames.isInternal(name) && Files.isDirectory(p, LinkOption.NOFOLLOW_LINKS)) {
                present.add(name);
            }
        }
        if (!present.equals(expected)) {
            return false;
        }
        for (GenericTrajectory<?> t : set.getTrajectories()) {
            Path file = dir.resolve(SpaceLayout.trajectoryFolder(t.getID())).resolve(SpaceLayout.TRAJECTORY_FILE);
            BasicFileAttributes a = StoredFile.attributes(file);
            if (a == null || !a.isRegularFile()) {
                return false;
            }
            if (StoredOrigins.get(t) instanceof StoredFile source && source.sameAs(a)) {
                continue;
            }
            byte[] old = readAll(file);
            trajectories.check(t, file.toString());
            ByteArrayOutputStream now = new ByteArrayOutputStream(old.length + 64);
            trajectories.write(t, now, file.toString());
            if (now.size() != old.length || !Arrays.equals(now.toByteArray(), old)) {
                return false;
            }
        }
        return true;
    }

    private static byte[] readAll(Path file) throws StorageException {
        try {
            return Files.readAllBytes(file);
        } catch (IOException e) {
            throw new StorageException(file, "cannot read: " + AtomicFiles.describe(e), e);
        }
    }

    /**
     * Creates the folder {@code dir}, which must not exist; errors name {@code shown}.
     *
     * @throws StorageException where it exists or cannot be created
     */
    static void createFolder(Path dir, Path shown) throws StorageException {
        try {
            Files.createDirectory(dir);
        } catch (FileAlreadyExistsException e) {
            throw new StorageException(shown, "cannot create folder " + dir + ": it already exists", e);
        } catch (IOException e) {
            throw new StorageException(shown, "cannot create folder " + dir + ": " + AtomicFiles.describe(e), e);
        }
    }
}
