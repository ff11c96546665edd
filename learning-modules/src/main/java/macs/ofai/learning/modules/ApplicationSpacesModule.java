package macs.ofai.learning.modules;

import java.io.IOException;
import java.nio.channels.FileChannel;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.rmi.RemoteException;
import java.util.HashMap;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;
import java.util.concurrent.locks.ReentrantLock;
import java.util.concurrent.locks.ReentrantReadWriteLock;

import macs.ofai.learning.channelExtraction.ChannelExtractor;
import macs.ofai.learning.characterisation.EventCharacteriser;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleReader;
import macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleReaderFactory;
import macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleWriter;
import macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleWriterFactory;
import macs.ofai.learning.modules.rmi.ApplicationSpaceStatus;
import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;
import macs.ofai.learning.partitioning.Partitioner;
import macs.ofai.tools.ParameterProvider;
import macs.ofai.tools.ParameterSchema;
import macs.ofai.tools.ParameterSchema.Kind;

/**
 * The Application Spaces Module (spec 3.3.1): holds the ApplicationSpaces the learning works on
 * and serves them over RMI.
 *
 * <p>Parameters: either {@code ID} (a new, empty module of that ID) or the reader trio
 * {@code ModuleLocationReader} (a folder, relative to the config file), {@code MediatypeReader}
 * ({@code filesystem}) and {@code ApplicationSpacesModuleReaderPackage} ({@code DEFAULT} for the
 * built-in readers); optionally the writer trio {@code ModuleLocationWriter},
 * {@code MediatypeWriter}, {@code ApplicationSpacesModuleWriterPackage}. Without a writer nothing
 * is saved (as the spec says).
 *
 * <p>Durability (beyond the spec): with a writer, every TrajectorySet is written to
 * ModuleLocationWriter before {@link #addTrajectorySet} returns, and every Partitioner,
 * ChannelExtractor and EventCharacteriser (with its space) before its {@code add…} returns; so a
 * killed process loses nothing it acknowledged. Where the writer location differs from the reader
 * location, the module read is first copied there whole, and a marker file
 * {@code <ModuleLocationWriter>.open} beside it says that the copy there is newer than the reader
 * location; {@link #stopModule()} writes the module and removes the marker. Started again with a
 * marker present, the module reads ModuleLocationWriter instead of ModuleLocationReader (it
 * recovers what the killed process had acknowledged). Parameter {@code PersistEachTrajectorySet}
 * ({@code true} by default) turns this off, leaving the spec's behaviour: saved on stop only.
 *
 * <p>Nothing stored is replaced unasked: where the module would replace what ModuleLocationWriter
 * already holds — a new, empty module (parameter {@code ID}), or one read from another location —
 * it refuses to start, naming the folder and parameter {@code ExistingWriterLocation}, unless that
 * says {@code backup} (the old content is renamed to {@code <ModuleLocationWriter>.backup-<date>}
 * before the first write) or {@code replace}. Reading and writing the same folder, and recovering
 * after a kill, replace nothing.
 *
 * <p>Thread-safe: any number of clients may add and read at once. Durable adds of different
 * TrajectorySets run together and share their forces (group commit in the writer), adds of the
 * same set are applied in order; adding a derived object, saving and stopping wait for the adds
 * in progress.
 */
public class ApplicationSpacesModule implements ApplicationSpacesModuleInterface, AutoCloseable {

    /** The accepted parameters. */
    public static final ParameterSchema PARAMETERS = new ParameterSchema()
            .optional("ID", Kind.STRING, "the ID of a new, empty module")
            .optional("ModuleLocationReader", Kind.PATH, "where the module is read from")
            .optional("MediatypeReader", Kind.STRING, "the medium read from (filesystem)")
            .optional("ApplicationSpacesModuleReaderPackage", Kind.STRING, "the reader package (DEFAULT)")
            .optional("ModuleLocationWriter", Kind.PATH, "where the module is written to")
            .optional("MediatypeWriter", Kind.STRING, "the medium written to (filesystem)")
            .optional("ApplicationSpacesModuleWriterPackage", Kind.STRING, "the writer package (DEFAULT)")
            .optional("PersistEachTrajectorySet", Kind.BOOLEAN, "write each added set at once (default true)")
            .choice("ExistingWriterLocation", false, "what to do where ModuleLocationWriter already holds data this"
                    + " module would replace (a new module, or one read from elsewhere): refuse to start"
                    + " (default), backup (rename it to <ModuleLocationWriter>.backup-<date> first) or replace",
                    "refuse", "backup", "replace")
            .rule(ApplicationSpacesModule::checkTrios);

    private static final String[] READER = {"ModuleLocationReader", "MediatypeReader",
        "ApplicationSpacesModuleReaderPackage"};
    private static final String[] WRITER = {"ModuleLocationWriter", "MediatypeWriter",
        "ApplicationSpacesModuleWriterPackage"};

    private static void checkTrios(ParameterProvider p) {
        int readers = count(p, READER);
        if (p.has("ID") && readers > 0) {
            throw p.error("ID", "give ID (a new module) or the reader parameters "
                    + String.join(", ", READER) + ", not both");
        }
        if (!p.has("ID") && readers == 0) {
            throw p.error("ID", "is missing: give ID (a new module) or " + String.join(", ", READER));
        }
        for (String[] trio : new String[][] {READER, WRITER}) {
            int n = count(p, trio);
            if (n > 0 && n < 3) {
                for (String name : trio) {
                    if (!p.has(name)) {
                        throw p.error(name, "is missing (" + String.join(", ", trio) + " go together)");
                    }
                }
            }
        }
    }

    private static int count(ParameterProvider p, String[] names) {
        int n = 0;
        for (String s : names) {
            n += p.has(s) ? 1 : 0;
        }
        return n;
    }

    private final macs.ofai.learning.data.ApplicationSpacesModule data;
    private final ApplicationSpacesModuleWriter writer;
    private final String writerLocation;
    private final Path marker;
    private final boolean persistEach;
    /** Guards {@link #data} and the counters: readers share it, mutations hold it briefly. */
    private final ReentrantReadWriteLock lock = new ReentrantReadWriteLock();
    /** Durable adds share it while they write; derived objects, save and stop take it alone. */
    private final ReentrantReadWriteLock storeLock = new ReentrantReadWriteLock();
    /** Adds of the same TrajectorySet (by hash of space and set ID) write and apply in order. */
    private final ReentrantLock[] sameSet = new ReentrantLock[64];
    private final Object initialising = new Object();
    private final String existingWriterLocation;
    private final Map<String, Long> adds = new HashMap<>();
    private final Map<String, Map<String, Long>> partitionerRevisions = new HashMap<>();
    private final Map<String, Map<String, Long>> extractorRevisions = new HashMap<>();
    private final Map<String, Map<String, Long>> characteriserRevisions = new HashMap<>();
    private volatile boolean closed;
    private volatile boolean writerInitialised;
    /** Whether the writer location was found free, or made free by its policy. */
    private boolean writerLocationReady;

    /**
     * Creates the module: empty, or read from ModuleLocationReader (or, after an unclean stop,
     * from ModuleLocationWriter).
     *
     * @throws macs.ofai.tools.ParameterException naming the parameter at fault, also where reading
     *         or the first write fails
     */
    public ApplicationSpacesModule(ParameterProvider p) {
        PARAMETERS.check(p);
        for (int i = 0; i < sameSet.length; i++) {
            sameSet[i] = new ReentrantLock();
        }
        this.persistEach = p.getBoolean("PersistEachTrajectorySet", true);
        this.existingWriterLocation = p.has("ExistingWriterLocation")
                ? p.getChoice("ExistingWriterLocation", "refuse", "backup", "replace").toLowerCase(java.util.Locale.ROOT)
                : "refuse";
        if (p.has("ModuleLocationWriter")) {
            try {
                this.writer = ApplicationSpacesModuleWriterFactory.getWriter(p.getString("MediatypeWriter"),
                        p.getString("ApplicationSpacesModuleWriterPackage"));
            } catch (IOException e) {
                throw p.error("MediatypeWriter", e.getMessage(), e);
            }
            Path w = p.getPath("ModuleLocationWriter");
            this.writerLocation = w.toString();
            this.marker = w.resolveSibling(w.getFileName() + ".open");
        } else {
            this.writer = null;
            this.writerLocation = null;
            this.marker = null;
        }
        boolean recovering = marker != null && Files.exists(marker);
        if (recovering) {
            this.data = read(p, "ModuleLocationWriter", "MediatypeWriter", "ApplicationSpacesModuleWriterPackage");
            System.err.println(p.getSource() + ": ApplicationSpacesModule recovered from " + writerLocation
                    + " (the last run did not stop cleanly)");
        } else if (p.has("ID")) {
            this.data = new macs.ofai.learning.data.ApplicationSpacesModule(p.getString("ID"));
        } else {
            this.data = read(p, READER[0], READER[1], READER[2]);
        }
        // where the writer location is not the reader location, it must hold the whole module before
        // the first set is written there incrementally; done at the first add, so that a create
        // test (ModuleManager -c) writes nothing
        boolean sameFolder = writer != null && p.has("ModuleLocationReader")
                && samePlace(p.getPath("ModuleLocationReader"), p.getPath("ModuleLocationWriter"));
        this.writerInitialised = writer == null || !persistEach || recovering || sameFolder;
        // what the first write would replace: the writer location's content, unless it is this
        // module's own store (read from there, or recovered from there)
        this.writerLocationReady = writer == null || recovering || sameFolder
                || !existingData(p) || existingWriterLocation.equals("replace");
        for (ApplicationSpace s : data.getApplicationSpaces()) {
            adds.put(s.getID(), 0L);
            s.getPartitioners().keySet().forEach(n -> revisions(partitionerRevisions, s.getID()).put(n, 1L));
            s.getChannelExtractors().keySet().forEach(n -> revisions(extractorRevisions, s.getID()).put(n, 1L));
            s.getEventCharacterisers().keySet().forEach(n -> revisions(characteriserRevisions, s.getID()).put(n, 1L));
        }
    }

    private static boolean samePlace(Path a, Path b) {
        return a.toAbsolutePath().normalize().equals(b.toAbsolutePath().normalize());
    }

    /**
     * Whether the writer location holds data that the first write would replace; refuses to start
     * where it does and ExistingWriterLocation is {@code refuse}.
     */
    private boolean existingData(ParameterProvider p) {
        boolean holds;
        try {
            holds = writer.holdsData(writerLocation);
        } catch (IOException e) {
            throw p.error("ModuleLocationWriter", "cannot examine " + writerLocation + ": " + e.getMessage(), e);
        }
        if (holds && existingWriterLocation.equals("refuse")) {
            String what = p.has("ID") ? "this new, empty module '" + p.getString("ID") + "'"
                    : "the module read from " + p.getPath("ModuleLocationReader");
            throw p.error("ModuleLocationWriter", writerLocation + " already holds stored data (an"
                    + " ApplicationSpacesModule), which " + what + " would replace: refusing to start. To continue"
                    + " that module, read it (ModuleLocationReader = the same folder, as"
                    + " config/ApplicationSpacesModuleLearned.xml does); to keep it and start anew, set parameter"
                    + " ExistingWriterLocation to backup (it is renamed to " + writerLocation + ".backup-<date>)"
                    + " or move it away; to delete it, set ExistingWriterLocation to replace");
        }
        return holds;
    }

    /**
     * Makes the writer location ready for the first write that could replace its content: applies
     * ExistingWriterLocation's {@code backup} (once). Called with the store lock or the
     * initialisation monitor held.
     */
    private void prepareWriterLocation() throws IOException {
        if (writerLocationReady) {
            return;
        }
        if (existingWriterLocation.equals("backup") && writer.holdsData(writerLocation)) {
            String backup = writer.keepAsBackup(writerLocation);
            System.err.println("ApplicationSpacesModule " + data.getID() + ": kept what " + writerLocation
                    + " held as " + backup + " (ExistingWriterLocation backup)");
        }
        writerLocationReady = true;
    }

    private static macs.ofai.learning.data.ApplicationSpacesModule read(ParameterProvider p, String location,
            String medium, String pkg) {
        ApplicationSpacesModuleReader reader;
        try {
            reader = p.has(medium) ? ApplicationSpacesModuleReaderFactory.getReader(p.getString(medium), p.getString(pkg))
                    : ApplicationSpacesModuleReaderFactory.getReader("filesystem");
        } catch (IOException e) {
            throw p.error(medium, e.getMessage(), e);
        }
        Path where = p.getPath(location);
        try {
            return reader.read(where.toString());
        } catch (IOException e) {
            throw p.error(location, "cannot read the ApplicationSpacesModule at " + where + ": " + e.getMessage(), e);
        }
    }

    /** Copies the module whole to the writer location and marks it newer (once; adds wait for it). */
    private void initialiseWriter() throws IOException {
        if (writerInitialised) {
            return;
        }
        synchronized (initialising) {
            if (!writerInitialised) {
                prepareWriterLocation();
                lock.readLock().lock();
                try {
                    writer.write(data, writerLocation);
                } finally {
                    lock.readLock().unlock();
                }
                createMarker();
                writerInitialised = true;
            }
        }
    }

    private void createMarker() throws IOException {
        if (!Files.exists(marker)) {
            Files.writeString(marker, "ApplicationSpacesModule " + data.getID()
                    + ": this copy is newer than the reader location until the module is stopped\n");
            try (FileChannel c = FileChannel.open(marker, StandardOpenOption.WRITE)) {
                c.force(true);
            }
            try (FileChannel d = FileChannel.open(marker.toAbsolutePath().getParent(), StandardOpenOption.READ)) {
                d.force(true);
            } catch (IOException e) {
                // a folder that cannot be opened for force: the marker is as durable as the file system makes it
            }
        }
    }

    private static Map<String, Long> revisions(Map<String, Map<String, Long>> all, String space) {
        return all.computeIfAbsent(space, k -> new TreeMap<>());
    }

    @Override
    public String getID() {
        return data.getID();
    }

    private void requireOpen() {
        if (closed) {
            throw new IllegalStateException("ApplicationSpacesModule " + data.getID() + " is stopped");
        }
    }

    private static void requireID(String spaceID) {
        if (spaceID == null || spaceID.isBlank()) {
            throw new IllegalArgumentException("an ApplicationSpace ID must not be blank");
        }
    }

    @Override
    public void addTrajectorySet(String applicationSpaceID, TrajectorySet set) throws RemoteException {
        requireID(applicationSpaceID);
        if (set == null) {
            throw new IllegalArgumentException("no TrajectorySet given for ApplicationSpace '" + applicationSpaceID + "'");
        }
        storeLock.readLock().lock();
        try {
            requireOpen();
            ReentrantLock same = sameSet[Math.floorMod(applicationSpaceID.hashCode() * 31 + set.getID().hashCode(),
                    sameSet.length)];
            same.lock();
            try {
                if (writer != null && persistEach) {
                    try {
                        initialiseWriter();
                        writer.writeTrajectorySet(applicationSpaceID, set, writerLocation);
                    } catch (IOException e) {
                        throw new RemoteException("ApplicationSpacesModule " + data.getID() + ": TrajectorySet '"
                                + set.getID() + "' of '" + applicationSpaceID + "' could not be stored (not added): "
                                + e.getMessage(), e);
                    }
                }
                lock.writeLock().lock();
                try {
                    data.getOrCreateApplicationSpace(applicationSpaceID).addTrajectorySet(set);
                    adds.merge(applicationSpaceID, 1L, Long::sum);
                } finally {
                    lock.writeLock().unlock();
                }
            } finally {
                same.unlock();
            }
        } finally {
            storeLock.readLock().unlock();
        }
    }

    @Override
    public Set<String> getApplicationSpaceIDs() {
        lock.readLock().lock();
        try {
            return new TreeSet<>(data.getApplicationSpaceIDs());
        } finally {
            lock.readLock().unlock();
        }
    }

    /**
     * A copy of the space: its own maps, the same (never changed) TrajectorySets and derived
     * objects, so that RMI serialises it outside the lock while adds go on.
     */
    @Override
    public ApplicationSpace getApplicationSpace(String applicationSpaceID) {
        lock.readLock().lock();
        try {
            ApplicationSpace s = data.getApplicationSpace(applicationSpaceID);
            return s == null ? null : copy(s);
        } finally {
            lock.readLock().unlock();
        }
    }

    private static ApplicationSpace copy(ApplicationSpace s) {
        ApplicationSpace c = new ApplicationSpace(s.getID());
        s.getTrajectorySets().forEach(c::addTrajectorySet);
        s.getPartitioners().forEach(c::addPartitioner);
        s.getChannelExtractors().forEach(c::addChannelExtractor);
        s.getEventCharacterisers().forEach(c::addEventCharacteriser);
        return c;
    }

    @Override
    public int getNumberOfTrajectorySets(String applicationSpaceID) {
        lock.readLock().lock();
        try {
            ApplicationSpace s = data.getApplicationSpace(applicationSpaceID);
            return s == null ? 0 : s.size();
        } finally {
            lock.readLock().unlock();
        }
    }

    @Override
    public Set<String> getTrajectorySetIDs(String applicationSpaceID) {
        lock.readLock().lock();
        try {
            ApplicationSpace s = data.getApplicationSpace(applicationSpaceID);
            return s == null ? Set.of() : new TreeSet<>(s.getTrajectorySetIDs());
        } finally {
            lock.readLock().unlock();
        }
    }

    @Override
    public TrajectorySet getTrajectorySet(String applicationSpaceID, String trajectorySetID) {
        lock.readLock().lock();
        try {
            ApplicationSpace s = data.getApplicationSpace(applicationSpaceID);
            return s == null ? null : s.getTrajectorySet(trajectorySetID);
        } finally {
            lock.readLock().unlock();
        }
    }

    private interface Store {
        void into(ApplicationSpace s);
    }

    private void addDerived(String spaceID, String name, Object object, String kind, Store store,
            Map<String, Map<String, Long>> revisions) throws RemoteException {
        requireID(spaceID);
        if (name == null || name.isBlank() || object == null) {
            throw new IllegalArgumentException("a " + kind + " needs a name and an object");
        }
        storeLock.writeLock().lock();
        try {
            requireOpen();
            ApplicationSpace s;
            ApplicationSpace updated;
            lock.readLock().lock();
            try {
                s = data.getApplicationSpace(spaceID);
                if (s == null) {
                    throw new IllegalArgumentException("ApplicationSpacesModule " + data.getID()
                            + " has no ApplicationSpace '" + spaceID + "'");
                }
                updated = copy(s);
            } finally {
                lock.readLock().unlock();
            }
            store.into(updated);
            if (writer != null && persistEach) {
                try {
                    initialiseWriter();
                    writer.writeApplicationSpace(updated, writerLocation);
                } catch (IOException e) {
                    throw new RemoteException("ApplicationSpacesModule " + data.getID() + ": " + kind + " '" + name
                            + "' of '" + spaceID + "' could not be stored (not added): " + e.getMessage(), e);
                }
            }
            lock.writeLock().lock();
            try {
                store.into(s);
                revisions(revisions, spaceID).merge(name, 1L, Long::sum);
            } finally {
                lock.writeLock().unlock();
            }
        } finally {
            storeLock.writeLock().unlock();
        }
    }

    @Override
    public void addPartitioner(String applicationSpaceID, String name, Partitioner partitioner) throws RemoteException {
        addDerived(applicationSpaceID, name, partitioner, "Partitioner", s -> s.addPartitioner(name, partitioner),
                partitionerRevisions);
    }

    @Override
    public void addChannelExtractor(String applicationSpaceID, String name, ChannelExtractor extractor)
            throws RemoteException {
        addDerived(applicationSpaceID, name, extractor, "ChannelExtractor", s -> s.addChannelExtractor(name, extractor),
                extractorRevisions);
    }

    @Override
    public void addEventCharacteriser(String applicationSpaceID, String name, EventCharacteriser characteriser)
            throws RemoteException {
        addDerived(applicationSpaceID, name, characteriser, "EventCharacteriser",
                s -> s.addEventCharacteriser(name, characteriser), characteriserRevisions);
    }

    @Override
    public Partitioner getPartitioner(String applicationSpaceID, String name) {
        lock.readLock().lock();
        try {
            ApplicationSpace s = data.getApplicationSpace(applicationSpaceID);
            return s == null ? null : s.getPartitioner(name);
        } finally {
            lock.readLock().unlock();
        }
    }

    @Override
    public ChannelExtractor getChannelExtractor(String applicationSpaceID, String name) {
        lock.readLock().lock();
        try {
            ApplicationSpace s = data.getApplicationSpace(applicationSpaceID);
            return s == null ? null : s.getChannelExtractor(name);
        } finally {
            lock.readLock().unlock();
        }
    }

    @Override
    public EventCharacteriser getEventCharacteriser(String applicationSpaceID, String name) {
        lock.readLock().lock();
        try {
            ApplicationSpace s = data.getApplicationSpace(applicationSpaceID);
            return s == null ? null : s.getEventCharacteriser(name);
        } finally {
            lock.readLock().unlock();
        }
    }

    @Override
    public ApplicationSpaceStatus getStatus(String applicationSpaceID) {
        lock.readLock().lock();
        try {
            ApplicationSpace s = data.getApplicationSpace(applicationSpaceID);
            if (s == null) {
                return null;
            }
            return new ApplicationSpaceStatus(s.getID(), s.size(), adds.getOrDefault(s.getID(), 0L),
                    new TreeSet<>(s.getTrajectorySetIDs()), revisions(partitionerRevisions, s.getID()),
                    revisions(extractorRevisions, s.getID()), revisions(characteriserRevisions, s.getID()));
        } finally {
            lock.readLock().unlock();
        }
    }

    @Override
    public void save() throws RemoteException {
        if (writer == null) {
            throw new IllegalStateException("ApplicationSpacesModule " + data.getID()
                    + " was configured without ModuleLocationWriter: nothing to save to");
        }
        storeLock.writeLock().lock();
        try {
            synchronized (initialising) {
                prepareWriterLocation();
            }
            lock.readLock().lock();
            try {
                writer.write(data, writerLocation);
            } finally {
                lock.readLock().unlock();
            }
            writerInitialised = true;
        } catch (IOException e) {
            throw new RemoteException("ApplicationSpacesModule " + data.getID() + ": saving to " + writerLocation
                    + " failed: " + e.getMessage(), e);
        } finally {
            storeLock.writeLock().unlock();
        }
    }

    /** The stored module itself (for tests and in-process use; not a copy). */
    public macs.ofai.learning.data.ApplicationSpacesModule getApplicationSpacesModule() {
        return data;
    }

    /**
     * Writes the module to ModuleLocationWriter (where one is configured) and stops taking adds.
     *
     * @throws IOException if saving failed (the module stays open so that it can be retried)
     */
    public void stopModule() throws IOException {
        if (writer != null) {
            storeLock.writeLock().lock();
            try {
                save();
                closed = true;
                // the writer location now holds exactly the module: no longer newer than the reader's
                Files.deleteIfExists(marker);
            } finally {
                storeLock.writeLock().unlock();
            }
        }
        close();
    }

    /** Stops taking adds without saving. */
    @Override
    public void close() {
        storeLock.writeLock().lock();
        try {
            closed = true;
        } finally {
            storeLock.writeLock().unlock();
        }
    }
}
