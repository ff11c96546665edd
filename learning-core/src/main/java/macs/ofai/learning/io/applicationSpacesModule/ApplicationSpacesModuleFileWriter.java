package macs.ofai.learning.io.applicationSpacesModule;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Objects;
import java.util.Set;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.ApplicationSpacesModule;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.io.internal.AtomicFiles;
import macs.ofai.learning.io.internal.FolderNames;
import macs.ofai.learning.io.MediaType;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.applicationSpace.ApplicationSpaceFileWriter;
import macs.ofai.learning.io.internal.SpaceLayout;
import macs.ofai.learning.io.trajectory.GenericTrajectoryXMLFileWriter;

/**
 * Writes an ApplicationSpacesModule into a module folder, one folder per ApplicationSpace (spec
 * 2.3, 3.3.1); whole, per space, or one TrajectorySet at a time. How a failure or a crash leaves
 * the stored module intact is described in the
 * {@linkplain macs.ofai.learning.io.applicationSpacesModule package description}.
 *
 * <p>Thread-safe; the mutations of all writers in one process are serialised. One process at a
 * time may write a module folder.
 */
public final class ApplicationSpacesModuleFileWriter implements ApplicationSpacesModuleWriter {
    /** The marker file a written module folder carries. */
    public static final String MARKER = ".ApplicationSpacesModule";

    private final ApplicationSpaceFileWriter spaces;
    private final boolean durable;

    /** A writer forcing everything to the device before renaming it into place. */
    public ApplicationSpacesModuleFileWriter() {
        this(new GenericTrajectoryXMLFileWriter(), true);
    }

    /**
     * @param trajectories the trajectory writer (e.g. over a custom DataTypeRegistry)
     * @param durable      whether whole-module and per-space writes force files and folders to the
     *                     device (atomicity holds either way); {@link #writeTrajectorySet} always
     *                     forces
     */
    public ApplicationSpacesModuleFileWriter(GenericTrajectoryXMLFileWriter trajectories, boolean durable) {
        this.spaces = new ApplicationSpaceFileWriter(Objects.requireNonNull(trajectories), durable);
        this.durable = durable;
    }

    @Override
    public String getMediaType() {
        return MediaType.FILESYSTEM;
    }

    @Override
    public void write(ApplicationSpacesModule module, String location) throws IOException {
        write(module, Path.of(location));
    }

    /**
     * Mirrors {@code module} into the folder {@code folder}; see the package description.
     *
     * @throws StorageException naming what could not be stored; the stored module is then unchanged
     */
    public void write(ApplicationSpacesModule module, Path folder) throws IOException {
        Objects.requireNonNull(module, "ApplicationSpacesModule");
        ApplicationSpaceFileWriter.storageLock().lock();
        try {
            writeLocked(module, folder);
        } finally {
            ApplicationSpaceFileWriter.storageLock().unlock();
        }
    }

    private void writeLocked(ApplicationSpacesModule module, Path folder) throws IOException {
        List<String> names = new ArrayList<>();
        for (ApplicationSpace s : module.getApplicationSpaces()) {
            names.add(spaceFolder(s.getID(), folder));
        }
        if (!Files.exists(folder, LinkOption.NOFOLLOW_LINKS)) {
            writeNew(module, names, folder);
            return;
        }
        requireModuleFolder(folder);
        List<ApplicationSpaceFileWriter.Staged> staged = new ArrayList<>();
        try {
            int i = 0;
            for (ApplicationSpace s : module.getApplicationSpaces()) {
                staged.add(spaces.stage(s, folder.resolve(names.get(i++))));
            }
        } catch (IOException | RuntimeException e) {
            staged.forEach(ApplicationSpaceFileWriter.Staged::abort);
            throw e;
        }
        for (ApplicationSpaceFileWriter.Staged s : staged) {
            s.commit();
        }
        Set<String> keep = new HashSet<>(names);
        for (Path p : list(folder)) {
            String name = p.getFileName().toString();
            if (!FolderNames.isInternal(name) && !keep.contains(name) && Files.isDirectory(p, LinkOption.NOFOLLOW_LINKS)) {
                Path del = AtomicFiles.temporarySibling(p, "del");
                AtomicFiles.moveAtomically(p, del);
                AtomicFiles.deleteTree(del);
            } else if (FolderNames.isInternal(name) && name.matches("\\..+\\.(new|del|tmp)-[0-9a-f]{16}")) {
                AtomicFiles.deleteTree(p);
            }
        }
        writeMarker(folder, module.getID());
        if (durable) {
            AtomicFiles.forceFolder(folder);
        }
    }

    private void writeNew(ApplicationSpacesModule module, List<String> names, Path folder) throws IOException {
        Path parent = folder.toAbsolutePath().getParent();
        ApplicationSpaceFileWriter.createDurably(parent);
        Path tmp = AtomicFiles.temporarySibling(folder, "new");
        try {
            Files.createDirectory(tmp);
            int i = 0;
            for (ApplicationSpace s : module.getApplicationSpaces()) {
                String name = names.get(i++);
                spaces.writeInto(s, tmp.resolve(name), folder.resolve(name), durable);
            }
            writeMarker(tmp, module.getID());
            if (durable) {
                AtomicFiles.forceFolder(tmp);
            }
            AtomicFiles.moveAtomically(tmp, folder);
        } catch (IOException | RuntimeException e) {
            try {
                AtomicFiles.deleteTree(tmp);
            } catch (IOException ignored) {
                // a hidden sibling is invisible to readers
            }
            throw e;
        }
        if (durable) {
            AtomicFiles.forceFolder(parent);
        }
    }

    @Override
    public void writeApplicationSpace(ApplicationSpace space, String location) throws IOException {
        writeApplicationSpace(space, Path.of(location));
    }

    /**
     * Mirrors one ApplicationSpace into the module folder {@code folder} (created where missing).
     *
     * @throws StorageException naming what could not be stored; the stored space is then unchanged
     */
    public void writeApplicationSpace(ApplicationSpace space, Path folder) throws IOException {
        String name = spaceFolder(space.getID(), folder);
        ApplicationSpaceFileWriter.storageLock().lock();
        try {
            prepareModuleFolder(folder);
            spaces.write(space, folder.resolve(name));
        } finally {
            ApplicationSpaceFileWriter.storageLock().unlock();
        }
    }

    @Override
    public void writeTrajectorySet(String spaceID, TrajectorySet set, String location) throws IOException {
        writeTrajectorySet(spaceID, set, Path.of(location));
    }

    /**
     * Stores one TrajectorySet into space {@code spaceID} of the module folder {@code folder}
     * (both created where missing), durable on return; see the package description.
     *
     * @throws StorageException naming what could not be stored; then nothing was changed
     */
    public void writeTrajectorySet(String spaceID, TrajectorySet set, Path folder) throws IOException {
        String name = spaceFolder(spaceID, folder);
        ApplicationSpaceFileWriter.storageLock().lock();
        try {
            prepareModuleFolder(folder);
            spaces.writeTrajectorySet(set, folder.resolve(name));
        } finally {
            ApplicationSpaceFileWriter.storageLock().unlock();
        }
    }

    @Override
    public boolean removeTrajectorySet(String spaceID, String setID, String location) throws IOException {
        Path folder = Path.of(location);
        Path space = folder.resolve(spaceFolder(spaceID, folder));
        if (!Files.isDirectory(space)) {
            return false;
        }
        return spaces.removeTrajectorySet(setID, space);
    }

    private void prepareModuleFolder(Path folder) throws IOException {
        if (Files.exists(folder, LinkOption.NOFOLLOW_LINKS)) {
            requireModuleFolder(folder);
        } else {
            ApplicationSpaceFileWriter.createDurably(folder);
        }
        if (!Files.exists(folder.resolve(MARKER))) {
            Path n = folder.toAbsolutePath().normalize().getFileName();
            writeMarker(folder, n == null ? "module" : n.toString());
        }
    }

    /** Refuses to mirror into a folder that is neither marked nor made of folders only. */
    private static void requireModuleFolder(Path folder) throws StorageException {
        if (!Files.isDirectory(folder)) {
            throw new StorageException(folder, "is not a folder; cannot store an ApplicationSpacesModule there");
        }
        if (Files.exists(folder.resolve(MARKER))) {
            return;
        }
        for (Path p : list(folder)) {
            String name = p.getFileName().toString();
            if (!FolderNames.isInternal(name) && !Files.isDirectory(p, LinkOption.NOFOLLOW_LINKS)) {
                throw new StorageException(folder, "holds the file '" + name + "' and no " + MARKER
                        + " marker: it does not look like an ApplicationSpacesModule folder, refusing to write"
                        + " (and thereby delete) into it");
            }
        }
    }

    private void writeMarker(Path folder, String moduleID) throws IOException {
        byte[] text = ("ApplicationSpacesModule " + moduleID + "\n").getBytes(StandardCharsets.UTF_8);
        AtomicFiles.write(folder.resolve(MARKER), out -> out.write(text));
    }

    private static String spaceFolder(String spaceID, Path folder) throws StorageException {
        try {
            return SpaceLayout.spaceFolder(Objects.requireNonNull(spaceID, "ApplicationSpace ID"));
        } catch (IllegalArgumentException e) {
            throw new StorageException(folder, "ApplicationSpace: " + e.getMessage(), e);
        }
    }

    private static List<Path> list(Path dir) throws StorageException {
        List<Path> out = new ArrayList<>();
        try (DirectoryStream<Path> ds = Files.newDirectoryStream(dir)) {
            ds.forEach(out::add);
        } catch (IOException e) {
            throw new StorageException(dir, "cannot list folder: " + e, e);
        }
        out.sort(null);
        return out;
    }
}
