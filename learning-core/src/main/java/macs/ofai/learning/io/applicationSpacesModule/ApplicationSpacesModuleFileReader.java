package macs.ofai.learning.io.applicationSpacesModule;

import java.io.IOException;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Objects;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.ApplicationSpacesModule;
import macs.ofai.learning.io.internal.FolderNames;
import macs.ofai.learning.io.internal.ModuleSwap;
import macs.ofai.learning.io.internal.SetJournal;
import macs.ofai.learning.io.MediaType;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.applicationSpace.ApplicationSpaceFileReader;
import macs.ofai.learning.io.internal.SpaceLayout;
import macs.ofai.learning.io.internal.StrayFolders;
import macs.ofai.learning.io.trajectory.GenericTrajectoryXMLFileReader;

/**
 * Reads a module folder written by {@link ApplicationSpacesModuleFileWriter} — whole or
 * incrementally, also after a crash of the writer (see the
 * {@linkplain macs.ofai.learning.io.applicationSpacesModule package description}) — or laid out
 * by hand in the same way (the demo module). Every non-hidden sub-folder is an ApplicationSpace
 * whose ID is the decoded folder name; the module's ID is the folder's name.
 *
 * <p>Thread-safe.
 */
public final class ApplicationSpacesModuleFileReader implements ApplicationSpacesModuleReader {
    private final ApplicationSpaceFileReader spaces;

    public ApplicationSpacesModuleFileReader() {
        this(new GenericTrajectoryXMLFileReader());
    }

    /** A reader using {@code trajectories} (e.g. over a custom DataTypeRegistry). */
    public ApplicationSpacesModuleFileReader(GenericTrajectoryXMLFileReader trajectories) {
        this.spaces = new ApplicationSpaceFileReader(Objects.requireNonNull(trajectories));
    }

    @Override
    public String getMediaType() {
        return MediaType.FILESYSTEM;
    }

    @Override
    public ApplicationSpacesModule read(String location) throws StorageException {
        return read(Path.of(location));
    }

    /**
     * Reads the module in {@code folder}.
     *
     * @throws StorageException where the folder is missing, or anything in it is malformed
     */
    public ApplicationSpacesModule read(Path folder) throws StorageException {
        Path n = folder.toAbsolutePath().normalize().getFileName();
        ApplicationSpacesModule module;
        try {
            module = new ApplicationSpacesModule(n == null ? folder.toString() : n.toString());
        } catch (IllegalArgumentException e) {
            throw new StorageException(folder, "the module's ID is its folder name: " + e.getMessage(), e);
        }
        // a writer killed while swapping a whole module in left the old one aside
        folder = ModuleSwap.readable(folder);
        requireFolder(folder);
        List<Path> entries = new ArrayList<>();
        try (DirectoryStream<Path> ds = Files.newDirectoryStream(folder)) {
            ds.forEach(entries::add);
        } catch (IOException e) {
            throw new StorageException(folder, "cannot list folder: " + e, e);
        }
        entries.sort(null);
        // sets acknowledged since the last checkpoint are read from the journal (after a crash of
        // the machine their folders may be incomplete)
        Map<String, Map<String, SetJournal.Entry>> journaled = new java.util.HashMap<>(SetJournal.read(folder));
        List<String> spaceNames = new ArrayList<>();
        for (Path p : entries) {
            String name = p.getFileName().toString();
            if (!FolderNames.isInternal(name) && Files.isDirectory(p)) {
                spaceNames.add(name);
            }
        }
        // a folder that breaks a rule of the layout is passed over, never a reason to refuse the store
        Map<String, StrayFolders.Stray> strays = StrayFolders.among(folder, spaceNames, FolderNames::decode,
                "ApplicationSpace");
        strays.values().forEach(StrayFolders::passOver);
        for (Path p : entries) {
            String name = p.getFileName().toString();
            if (FolderNames.isInternal(name) || !Files.isDirectory(p) || strays.containsKey(name)) {
                continue;
            }
            add(module, spaces.read(p, decode(name, p), journaled.getOrDefault(name, Map.of())), p);
            journaled.remove(name);
        }
        for (Map.Entry<String, Map<String, SetJournal.Entry>> e : journaled.entrySet()) {
            Path p = folder.resolve(e.getKey());
            add(module, spaces.read(p, decode(e.getKey(), p), e.getValue()), p);
        }
        return module;
    }

    private static void add(ApplicationSpacesModule module, ApplicationSpace space, Path p) throws StorageException {
        if (module.getApplicationSpace(space.getID()) != null) {
            throw new StorageException(p, "ApplicationSpace '" + space.getID() + "' is stored twice (in folders"
                    + " whose names differ only in Unicode normalisation)");
        }
        try {
            module.addApplicationSpace(space);
        } catch (IllegalArgumentException e) {
            throw new StorageException(p, e.getMessage(), e);
        }
    }

    @Override
    public ApplicationSpace readApplicationSpace(String spaceID, String location) throws StorageException {
        return readApplicationSpace(spaceID, Path.of(location));
    }

    /**
     * Reads ApplicationSpace {@code spaceID} of the module in {@code folder}.
     *
     * @throws StorageException where the module folder or the space is missing, or anything is malformed
     */
    public ApplicationSpace readApplicationSpace(String spaceID, Path folder) throws StorageException {
        folder = ModuleSwap.readable(folder);
        requireFolder(folder);
        String name;
        try {
            name = SpaceLayout.spaceFolder(spaceID);
        } catch (IllegalArgumentException e) {
            throw new StorageException(folder, "ApplicationSpace: " + e.getMessage(), e);
        }
        Path p = folder.resolve(name);
        Map<String, SetJournal.Entry> journaled = SetJournal.read(folder).getOrDefault(name, Map.of());
        if (!Files.isDirectory(p) && journaled.isEmpty()) {
            throw new StorageException(p, "ApplicationSpace '" + spaceID + "' does not exist in module folder " + folder);
        }
        return spaces.read(p, spaceID, journaled);
    }

    private static String decode(String name, Path where) throws StorageException {
        try {
            return FolderNames.decode(name);
        } catch (IllegalArgumentException e) {
            throw new StorageException(where, e.getMessage(), e);
        }
    }

    private static void requireFolder(Path folder) throws StorageException {
        if (!Files.isDirectory(folder)) {
            throw new StorageException(folder, Files.exists(folder) ? "is not a folder (ApplicationSpacesModule)"
                    : "ApplicationSpacesModule folder does not exist");
        }
    }
}
