package macs.ofai.learning.io.applicationSpace;

import java.io.IOException;
import java.nio.file.FileSystemException;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.attribute.BasicFileAttributes;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.TreeMap;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.Identifiers;
import macs.ofai.learning.data.TrajectoryDataException;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.data.internal.StoredOrigins;
import macs.ofai.learning.io.internal.AtomicFiles;
import macs.ofai.learning.io.internal.FolderNames;
import macs.ofai.learning.io.internal.SetJournal;
import macs.ofai.learning.io.internal.SpaceLayout;
import macs.ofai.learning.io.internal.StrayFolders;
import macs.ofai.learning.io.internal.SpaceTransaction;
import macs.ofai.learning.io.internal.StoredFile;
import macs.ofai.learning.io.MediaType;
import macs.ofai.learning.io.internal.ParallelIO;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.channelExtractor.ChannelExtractorStorage;
import macs.ofai.learning.io.eventCharacteriser.EventCharacteriserStorage;
import macs.ofai.learning.io.partitioner.PartitionerStorage;
import macs.ofai.learning.io.trajectory.GenericTrajectoryXMLFileReader;

/**
 * Reads an ApplicationSpace folder written by {@link ApplicationSpaceFileWriter} (layout in the
 * {@linkplain macs.ofai.learning.io.applicationSpace package description}): first every
 * TrajectorySet (several threads), then the Partitioners, ChannelExtractors and
 * EventCharacterisers with the space as context.
 *
 * <p>The space's ID is the decoded folder name, a set's ID its decoded folder name, a trajectory's
 * ID the {@code Id} in its file. Hidden names (a leading dot) are the writers' working folders and
 * are skipped — except a set renamed aside by a writer that died while replacing it, which is read
 * in place of the missing set; plain files beside the set folders are ignored. Every fault is a
 * {@link StorageException} naming the folder or file (and line): a missing folder, a trajectory
 * folder without {@code trajectory.xml}, a name that is not a valid encoding, trajectories of a set
 * that disagree on the application, and whatever the trajectory and object readers refuse.
 *
 * <p>Thread-safe.
 */
public final class ApplicationSpaceFileReader implements ApplicationSpaceReader {
    private final GenericTrajectoryXMLFileReader trajectories;

    public ApplicationSpaceFileReader() {
        this(new GenericTrajectoryXMLFileReader());
    }

    /** A reader using {@code trajectories} (e.g. one over a custom DataTypeRegistry). */
    public ApplicationSpaceFileReader(GenericTrajectoryXMLFileReader trajectories) {
        this.trajectories = Objects.requireNonNull(trajectories, "trajectories");
    }

    @Override
    public String getMediaType() {
        return MediaType.FILESYSTEM;
    }

    @Override
    public ApplicationSpace read(String location) throws StorageException {
        return read(Path.of(location));
    }

    /**
     * Reads the space in {@code folder}, whose decoded name is its ID.
     *
     * @throws StorageException where the folder is missing, or anything in it is malformed
     */
    public ApplicationSpace read(Path folder) throws StorageException {
        Path name = folder.toAbsolutePath().normalize().getFileName();
        if (name == null) {
            throw new StorageException(folder, "is not an ApplicationSpace folder");
        }
        return read(folder, decode(name.toString(), folder));
    }

    /**
     * Reads the space in {@code folder} under the ID {@code spaceID}.
     *
     * @throws StorageException where the folder is missing, or anything in it is malformed
     */
    public ApplicationSpace read(Path folder, String spaceID) throws StorageException {
        return read(folder, spaceID, Map.of());
    }

    /**
     * Reads the space in {@code folder} under the ID {@code spaceID}, taking the sets in
     * {@code journaled} (by set folder name) from the module's journal instead of their folders:
     * the module reader's view after a crash (see {@code io.internal.SetJournal}).
     *
     * @throws StorageException where the folder is missing, or anything in it is malformed
     */
    public ApplicationSpace read(Path folder, String spaceID, Map<String, SetJournal.Entry> journaled)
            throws StorageException {
        if (!journaled.isEmpty() && !Files.isDirectory(folder)) {
            ApplicationSpace space = new ApplicationSpace(spaceID);
            for (SetJournal.Entry e : journaled.values()) {
                space.addTrajectorySet(readJournaled(e, folder));
            }
            return space;
        }
        requireFolder(folder, "ApplicationSpace '" + spaceID + "'");
        Map<String, Path> setFolders = new TreeMap<>();
        Map<String, Path> aside = new TreeMap<>();
        for (Path p : list(folder)) {
            String name = p.getFileName().toString();
            if (!Files.isDirectory(p) || SpaceLayout.isReserved(name)) {
                continue;
            }
            if (FolderNames.isInternal(name)) {
                String target = SpaceLayout.asideTarget(name);
                if (target != null) {
                    aside.putIfAbsent(target, p);
                }
                continue;
            }
            setFolders.put(name, p);
        }
        aside.forEach((target, p) -> {
            if (!Files.exists(folder.resolve(target), LinkOption.NOFOLLOW_LINKS)) {
                setFolders.put(target, p);
            }
        });
        // a folder that breaks a rule of the layout is passed over, never a reason to refuse the store
        for (StrayFolders.Stray stray : StrayFolders.among(folder, new ArrayList<>(setFolders.keySet()),
                SpaceLayout::setID, "TrajectorySet").values()) {
            StrayFolders.passOver(stray);
            setFolders.remove(stray.folder().getFileName().toString());
        }
        setFolders.keySet().removeAll(journaled.keySet());
        List<Map.Entry<String, Path>> entries = new ArrayList<>(setFolders.entrySet());
        List<TrajectorySet> sets;
        try {
            sets = new ArrayList<>(ParallelIO.map(entries, e -> readTrajectorySet(e.getValue(),
                    setID(e.getKey(), e.getValue())), ParallelIO.readThreads()));
            for (SetJournal.Entry e : journaled.values()) {
                sets.add(readJournaled(e, folder));
            }
        } catch (StorageException e) {
            throw e;
        } catch (IOException e) {
            throw new StorageException(folder, e.toString(), e);
        }
        ApplicationSpace space;
        try {
            space = new ApplicationSpace(spaceID);
        } catch (IllegalArgumentException e) {
            throw new StorageException(folder, e.getMessage(), e);
        }
        for (int i = 0; i < sets.size(); i++) {
            TrajectorySet s = sets.get(i);
            // the journaled sets come after those of the folders; a journaled one is named by its folder
            Path where = i < entries.size() ? entries.get(i).getValue() : folder.resolve(SpaceLayout.setFolder(s.getID()));
            if (space.getTrajectorySet(s.getID()) != null) {
                throw new StorageException(where, "TrajectorySet '" + Identifiers.printable(s.getID())
                        + "' is stored twice (in folders whose names differ only in Unicode normalisation)");
            }
            try {
                space.addTrajectorySet(s);
            } catch (IllegalArgumentException e) {
                if (i < entries.size()) {
                    throw new StorageException(where, e.getMessage(), e);
                }
                // a journaled set that a folder's set already holds up to case: the folder's is older
                StrayFolders.passOver(new StrayFolders.Stray(where, "journaled: " + e.getMessage()));
            }
        }
        readObjects(folder.resolve(SpaceLayout.PARTITIONERS), space, Kind.PARTITIONER);
        readObjects(folder.resolve(SpaceLayout.CHANNEL_EXTRACTORS), space, Kind.CHANNEL_EXTRACTOR);
        readObjects(folder.resolve(SpaceLayout.EVENT_CHARACTERISERS), space, Kind.EVENT_CHARACTERISER);
        return space;
    }

    private enum Kind { PARTITIONER, CHANNEL_EXTRACTOR, EVENT_CHARACTERISER }

    private static void readObjects(Path dir, ApplicationSpace space, Kind kind) throws StorageException {
        if (!Files.isDirectory(dir)) {
            return;
        }
        for (Path p : list(dir)) {
            String fileName = p.getFileName().toString();
            if (!Files.isRegularFile(p)) {
                continue;
            }
            String name;
            try {
                name = SpaceLayout.objectName(fileName);
            } catch (IllegalArgumentException e) {
                throw new StorageException(p, e.getMessage(), e);
            }
            if (name == null) {
                continue;
            }
            try {
                switch (kind) {
                    case PARTITIONER -> space.addPartitioner(name, PartitionerStorage.FORMAT.read(p, space));
                    case CHANNEL_EXTRACTOR -> space.addChannelExtractor(name, ChannelExtractorStorage.FORMAT.read(p, space));
                    case EVENT_CHARACTERISER -> space.addEventCharacteriser(name,
                            EventCharacteriserStorage.FORMAT.read(p, space));
                }
            } catch (IllegalArgumentException e) {
                throw new StorageException(p, e.getMessage(), e);
            }
        }
    }

    /**
     * Reads the TrajectorySet in {@code folder}: one trajectory per (non-hidden) sub-folder.
     *
     * @throws StorageException where a trajectory folder lacks its file, a file is malformed, two
     *                          files hold the same ID, or the trajectories disagree on the application
     */
    public TrajectorySet readTrajectorySet(Path folder, String setID) throws StorageException {
        requireFolder(folder, "TrajectorySet '" + setID + "'");
        TrajectorySet set;
        try {
            set = new TrajectorySet(setID);
        } catch (IllegalArgumentException e) {
            throw new StorageException(folder, e.getMessage(), e);
        }
        for (Path p : list(folder)) {
            String name = p.getFileName().toString();
            if (FolderNames.isInternal(name)) {
                continue;
            }
            Path file = p.resolve(SpaceLayout.TRAJECTORY_FILE);
            // one look at the file tells a trajectory folder; only where it fails is p itself examined
            BasicFileAttributes before = fileAttributes(file, p);
            if (before == null) {
                if (!Files.isDirectory(p)) {
                    continue;
                }
                throw new StorageException(file, "missing: trajectory folder '" + name + "' of TrajectorySet '"
                        + setID + "' holds no " + SpaceLayout.TRAJECTORY_FILE);
            }
            if (!(before.isRegularFile() || before.isSymbolicLink() && Files.isRegularFile(file))) {
                throw new StorageException(file, "missing: trajectory folder '" + name + "' of TrajectorySet '"
                        + setID + "' holds no " + SpaceLayout.TRAJECTORY_FILE + " (not a regular file)");
            }
            GenericTrajectory<?> t = trajectories.readFile(file);
            // Remembered before the set may move its begin or end (which makes it forget): a
            // writer links this very file instead of writing the trajectory again.
            StoredFile origin = StoredFile.of(file, before);
            if (origin != null && origin.sameAs(StoredFile.attributes(file))) {
                StoredOrigins.set(t, origin);
            }
            if (set.getTrajectory(t.getID()) != null) {
                throw new StorageException(file, "trajectory '" + t.getID() + "' is stored twice in TrajectorySet '"
                        + setID + "'");
            }
            try {
                set.add(t);
            } catch (IllegalArgumentException e) {
                throw new StorageException(file, e.getMessage(), e);
            }
        }
        return set;
    }

    /** Reads a set from its journal record; errors name the file it stands for, in the journal. */
    private TrajectorySet readJournaled(SetJournal.Entry e, Path spaceFolder) throws StorageException {
        Path setFolder = spaceFolder.resolve(e.setFolder());
        TrajectorySet set = new TrajectorySet(setID(e.setFolder(), setFolder));
        for (SetJournal.TrajectoryFile f : e.files()) {
            String shown = setFolder.resolve(f.folder()).resolve(SpaceLayout.TRAJECTORY_FILE) + " (in the journal)";
            GenericTrajectory<?> t = trajectories.read(f.xml(), shown);
            try {
                set.add(t);
            } catch (TrajectoryDataException x) {
                throw new StorageException(shown, -1, x.getMessage(), x);
            }
        }
        return set;
    }

    /**
     * Returns the ID a stored folder (of an ApplicationSpace, a TrajectorySet or a trajectory)
     * stands for: its name, decoded.
     *
     * @throws StorageException naming the folder if its name is no encoded ID
     */
    public static String idOfFolder(Path folder) throws StorageException {
        Path name = folder.toAbsolutePath().normalize().getFileName();
        if (name == null) {
            throw new StorageException(folder, "is not a stored folder");
        }
        return decode(name.toString(), folder);
    }

    /**
     * The attributes of {@code file} in the entry {@code entry} of a set folder, or null where it
     * is missing or {@code entry} is no folder.
     */
    private static BasicFileAttributes fileAttributes(Path file, Path entry) throws StorageException {
        try {
            return Files.readAttributes(file, BasicFileAttributes.class, LinkOption.NOFOLLOW_LINKS);
        } catch (NoSuchFileException e) {
            return null;
        } catch (FileSystemException e) {
            if (!Files.isDirectory(entry)) {
                return null; // "Not a directory": a plain file beside the trajectory folders
            }
            throw new StorageException(file, "cannot read: " + AtomicFiles.describe(e), e);
        } catch (IOException e) {
            throw new StorageException(file, "cannot read: " + AtomicFiles.describe(e), e);
        }
    }

    private static void requireFolder(Path folder, String what) throws StorageException {
        if (!Files.isDirectory(folder)) {
            throw new StorageException(folder, Files.exists(folder) ? "is not a folder (" + what + ")"
                    : "folder of " + what + " does not exist");
        }
    }

    static String decode(String name, Path where) throws StorageException {
        try {
            return FolderNames.decode(name);
        } catch (IllegalArgumentException e) {
            throw new StorageException(where, e.getMessage(), e);
        }
    }

    private static String setID(String name, Path where) throws StorageException {
        try {
            return SpaceLayout.setID(name);
        } catch (IllegalArgumentException e) {
            throw new StorageException(where, e.getMessage(), e);
        }
    }

    private static List<Path> list(Path dir) throws StorageException {
        return SpaceTransaction.list(dir);
    }
}
