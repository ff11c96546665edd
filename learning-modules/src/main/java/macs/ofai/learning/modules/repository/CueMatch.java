package macs.ofai.learning.modules.repository;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.stream.Stream;

import macs.ofai.learning.characterisation.EventCharacterisationException;
import macs.ofai.learning.characterisation.EventCharacteriser;
import macs.ofai.learning.characterisation.PrototypeEventCharacteriser;
import macs.ofai.learning.characterisation.TrajectoryPrototype;
import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.applicationSpace.ApplicationSpaceFileReader;
import macs.ofai.learning.io.trajectory.GenericTrajectoryXMLFileReader;
import macs.ofai.learning.io.trajectory.GenericTrajectoryXMLFileWriter;

/**
 * The cue event of a behaviour that a new TrajectorySet's pre-application trajectories look most
 * like, by the trajectory prototypes the learning stored for the cue events (spec 4.2: a cue
 * event is described by its EventCharacterisers).
 *
 * <p>For every cue event of the behaviour's current entry that a {@link PrototypeEventCharacteriser}
 * of the event describes on all its channels, the distance of the set to the event is the root
 * mean square, over the event's channels, of {@link TrajectoryPrototype#distance} between the
 * set's {@link Part#PRE} trajectory and the event partition's PRE prototype (a z-score: 1 is a
 * typical member). The nearest event wins; of equally near ones the one of fewer TrajectorySets
 * (the more specific partition), then the lower partition number. Cost: O(cue events · channels ·
 * (samples + resolution)).
 *
 * @param event    the nearest cue event
 * @param distance its distance
 * @param next     the second nearest cue event, or null where there is one only
 * @param nextDistance its distance, or NaN
 */
public record CueMatch(AffordanceEvent event, double distance, AffordanceEvent next, double nextDistance) {

    /** A cue TrajectorySet that cannot be read or compared: the message names its folder or file and channel. */
    public static final class CueException extends Exception {
        private static final long serialVersionUID = 1L;

        CueException(String message, Throwable cause) {
            super(message, cause);
        }

        CueException(String message) {
            super(message);
        }
    }

    /**
     * The nearest cue event of {@code entry} to {@code set}.
     *
     * @param where where the set came from, for the messages
     * @throws CueException where the set lacks a cue channel or has no pre-application sample in
     *                      it, or no cue event of the entry is described by trajectory prototypes
     */
    public static CueMatch nearest(BehaviourAffordances entry, TrajectorySet set, String where) throws CueException {
        record Scored(AffordanceEvent event, double distance) {
        }
        List<Scored> scored = new ArrayList<>();
        for (AffordanceEvent e : entry.events()) {
            if (e.kind() != AffordanceEvent.Kind.CUE || e.channels().isEmpty()) {
                continue;
            }
            PrototypeEventCharacteriser c = describing(entry, e);
            if (c == null) {
                continue;
            }
            double sum = 0.0;
            for (String channel : e.channels()) {
                GenericTrajectory<?> t = set.getTrajectory(channel);
                if (t == null) {
                    throw new CueException(where + ": no trajectory '" + channel + "' (a channel of cue event " + e.id()
                            + "); the set has " + set.getTrajectoryIDs());
                }
                double d;
                try {
                    d = c.prototype(e.partition(), channel, Part.PRE).orElseThrow().distance(t);
                } catch (EventCharacterisationException x) {
                    throw new CueException(where + ", trajectory '" + channel + "': " + x.getMessage(), x);
                }
                sum += d * d;
            }
            scored.add(new Scored(e, Math.sqrt(sum / e.channels().size())));
        }
        if (scored.isEmpty()) {
            throw new CueException("behaviour '" + entry.behaviour() + "' has no cue event described by trajectory "
                    + "prototypes (a PrototypeEventCharacteriser on a CUE ChannelExtractor): nothing to compare " + where
                    + " with");
        }
        scored.sort(Comparator.comparingDouble(Scored::distance).thenComparingInt(s -> s.event().support())
                .thenComparingInt(s -> s.event().partition()));
        Scored best = scored.get(0);
        Scored next = scored.size() > 1 ? scored.get(1) : null;
        return new CueMatch(best.event(), best.distance(), next == null ? null : next.event(),
                next == null ? Double.NaN : next.distance());
    }

    /** The first characteriser of {@code e} with a PRE prototype of its partition on each of its channels, or null. */
    private static PrototypeEventCharacteriser describing(BehaviourAffordances entry, AffordanceEvent e) {
        for (String name : e.characterisers()) {
            EventCharacteriser c = entry.characterisers().get(name);
            if (c instanceof PrototypeEventCharacteriser p && p.isCharacterised() && e.channels().stream()
                    .allMatch(ch -> p.prototype(e.partition(), ch, Part.PRE).isPresent())) {
                return p;
            }
        }
        return null;
    }

    /**
     * Reads a TrajectorySet folder as an ApplicationSpacesModule stores it: one folder per
     * trajectory holding its {@code trajectory.xml} (the GenericTrajectory file format); hidden
     * entries and plain files are skipped. The set's ID is the folder's decoded name.
     *
     * @throws CueException naming the folder, or the file and line, where it is missing or malformed
     */
    public static TrajectorySet readSet(Path folder) throws CueException {
        if (!Files.isDirectory(folder)) {
            throw new CueException(folder + ": " + (Files.exists(folder) ? "is not a TrajectorySet folder" : "does not exist"));
        }
        try {
            TrajectorySet set = new TrajectorySet(ApplicationSpaceFileReader.idOfFolder(folder));
            GenericTrajectoryXMLFileReader reader = new GenericTrajectoryXMLFileReader();
            List<Path> entries;
            try (Stream<Path> s = Files.list(folder)) {
                entries = s.sorted().toList();
            }
            for (Path p : entries) {
                Path file = p.resolve(GenericTrajectoryXMLFileWriter.FILE_NAME);
                if (!p.getFileName().toString().startsWith(".") && Files.isRegularFile(file)) {
                    set.add(reader.readFile(file));
                }
            }
            if (set.size() == 0) {
                throw new CueException(folder + ": no trajectory folder with a " + GenericTrajectoryXMLFileWriter.FILE_NAME
                        + " in it (a TrajectorySet folder holds <trajectory ID>/" + GenericTrajectoryXMLFileWriter.FILE_NAME
                        + ")");
            }
            return set;
        } catch (StorageException e) {
            throw new CueException(e.getMessage(), e);
        } catch (IOException | IllegalArgumentException e) {
            throw new CueException(folder + ": " + e.getMessage(), e);
        }
    }
}
