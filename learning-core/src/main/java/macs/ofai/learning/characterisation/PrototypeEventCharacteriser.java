package macs.ofai.learning.characterisation;

import java.io.IOException;
import java.io.InvalidObjectException;
import java.io.ObjectInputStream;
import java.io.Serial;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;

import macs.ofai.learning.channelExtraction.ChannelExtractor;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.parameters.Parameter;
import macs.ofai.learning.parameters.ParameterGroup;
import macs.ofai.learning.parameters.ParameterSource;
import macs.ofai.learning.partitioning.Partitioner;

/**
 * Trajectory prototypes of the events of an ApplicationSpace (spec 3.1, 4.2): for every partition,
 * every relevant channel of it and both the cue ({@link Part#PRE}) and the outcome
 * ({@link Part#POST}), what the members' trajectories look like on the relative time axis of that
 * part.
 *
 * <p>Each member's part is resampled to {@link #getResolution()} evenly spaced points on [0, 1]
 * ({@link RelativeTimeResampler}: linear interpolation for numeric data, nearest sample for
 * categorical data). A numeric channel's prototype is the mean and the population standard
 * deviation at each point ({@link NumericPrototype}); a categorical channel's (Index, Action, …)
 * the mode and its frequency at each point ({@link CategoricalPrototype}).
 *
 * <p>The relevant channels of partition p are the ChannelExtractor's
 * {@code getRelevantChannels(p)}, or the Partitioner's where no ChannelExtractor is given. What
 * cannot be described is skipped and said in {@link #getNotes()}: a partition without members, a
 * channel missing in some member TrajectorySets (the prototype is made of the others, and its
 * {@code n} says how many), a part without samples in some members (likewise), a channel with no
 * usable member at all (no prototype). A Partitioner that names a TrajectorySet the space does
 * not hold, a channel whose data type changes between sets, and a value that is not finite are
 * errors. Cost: O(members · samples + members · resolution) per (partition, channel, part).
 *
 * <p>Characterised on a CUE ChannelExtractor, it also learns the space's cue events and what
 * each foretells ({@link CueModel}, {@link #getCueModel()}).
 *
 * <p>Config parameter ({@link #from}): {@link #RESOLUTION}. Not thread-safe while
 * {@link #characterise} runs; a characterised instance may be queried from many threads.
 */
public final class PrototypeEventCharacteriser implements EventCharacteriser {
    @Serial
    private static final long serialVersionUID = 1L;

    /** {@code Resolution}: the number of points of each prototype on the relative time axis. */
    public static final Parameter<Integer> RESOLUTION = Parameter.integer("Resolution", 2, RelativeTimeResampler.MAX_POINTS)
            .withDefault(32).description("points of each prototype on the relative time axis");

    /** The parameters of the PrototypeEventCharacteriser. */
    public static final ParameterGroup PARAMETERS = ParameterGroup.of("PrototypeEventCharacteriser", RESOLUTION);

    /** The number of points on the relative time axis unless the constructor says otherwise. */
    public static final int DEFAULT_RESOLUTION = RESOLUTION.defaultValue().orElseThrow();

    /** The parts described: the cue and the outcome. */
    private static final Part[] PARTS = {Part.PRE, Part.POST};

    private final int resolution;
    private Provenance provenance;
    private ArrayList<TrajectoryPrototype> prototypes = new ArrayList<>();
    private ArrayList<String> notes = new ArrayList<>();
    /** The cue events learned where the channels are CUE channels (DESIGN 13), or null. */
    private CueModel cueModel;

    /** Prototypes of {@link #DEFAULT_RESOLUTION} points. */
    public PrototypeEventCharacteriser() {
        this(DEFAULT_RESOLUTION);
    }

    /**
     * Prototypes of {@code resolution} points.
     *
     * @throws IllegalArgumentException outside 2 … {@link RelativeTimeResampler#MAX_POINTS}
     */
    public PrototypeEventCharacteriser(int resolution) {
        RESOLUTION.require(resolution);
        this.resolution = resolution;
    }

    /**
     * Returns a characteriser configured by {@code source} ({@link #RESOLUTION}).
     *
     * @throws IllegalArgumentException from the source, naming the parameter that is malformed or
     *         out of range
     */
    public static PrototypeEventCharacteriser from(ParameterSource source) {
        return new PrototypeEventCharacteriser(RESOLUTION.get(source));
    }

    /**
     * A characterisation made before (for readers): {@code prototypes} must have
     * {@code resolution} points and be unique by (partition, channel, part).
     *
     * @throws IllegalArgumentException if they are not
     */
    public static PrototypeEventCharacteriser of(int resolution, Provenance provenance,
            List<? extends TrajectoryPrototype> prototypes, List<String> notes) {
        return of(resolution, provenance, prototypes, notes, null);
    }

    /**
     * A characterisation made before, with the cue events learned with it (null: none).
     *
     * @throws IllegalArgumentException if the prototypes are not as {@link #of(int, Provenance, List, List)} says, or
     *                                  the cue model names an outcome the provenance has no partition for
     */
    public static PrototypeEventCharacteriser of(int resolution, Provenance provenance,
            List<? extends TrajectoryPrototype> prototypes, List<String> notes, CueModel cueModel) {
        if (cueModel != null) {
            for (CueModel.CueEvent e : cueModel.getEvents()) {
                if (e.outcomes().lastKey() >= provenance.numberOfPartitions()) {
                    throw new IllegalArgumentException("cue event " + e.number() + " names outcome " + e.outcomes().lastKey()
                            + " but the provenance has " + provenance.numberOfPartitions() + " partitions");
                }
            }
        }
        PrototypeEventCharacteriser c = ofPrototypes(resolution, provenance, prototypes, notes);
        c.cueModel = cueModel;
        return c;
    }

    private static PrototypeEventCharacteriser ofPrototypes(int resolution, Provenance provenance,
            List<? extends TrajectoryPrototype> prototypes, List<String> notes) {
        PrototypeEventCharacteriser c = new PrototypeEventCharacteriser(resolution);
        c.provenance = Objects.requireNonNull(provenance, "provenance");
        c.prototypes = sorted(prototypes, resolution);
        for (TrajectoryPrototype p : c.prototypes) {
            if (p.partition() >= provenance.numberOfPartitions()) {
                throw new IllegalArgumentException(p + " is of partition " + p.partition() + " but the provenance has "
                        + provenance.numberOfPartitions() + " partitions");
            }
        }
        c.notes = new ArrayList<>(notes);
        return c;
    }

    private static ArrayList<TrajectoryPrototype> sorted(List<? extends TrajectoryPrototype> prototypes, int resolution) {
        TreeMap<String, TrajectoryPrototype> byKey = new TreeMap<>();
        for (TrajectoryPrototype p : prototypes) {
            if (p.points() != resolution) {
                throw new IllegalArgumentException(p + " has " + p.points() + " points, not " + resolution);
            }
            if (byKey.put(key(p.partition(), p.channel(), p.part()), p) != null) {
                throw new IllegalArgumentException("two prototypes of partition " + p.partition() + ", '"
                        + p.channel() + "', " + p.part());
            }
        }
        return new ArrayList<>(byKey.values());
    }

    /** Sorts by partition, then channel, then part. */
    private static String key(int partition, String channel, Part part) {
        return String.format("%011d", (long) partition + Integer.MAX_VALUE) + '\u0000' + channel + '\u0000' + part.ordinal();
    }

    /** The number of points on the relative time axis. */
    public int getResolution() {
        return resolution;
    }

    /**
     * @throws EventCharacterisationException if the ChannelExtractor extracted channels for another
     *                                        number of partitions than the Partitioner has, the
     *                                        Partitioner names a TrajectorySet the space does not
     *                                        hold, a channel's data type differs between sets, or a
     *                                        value is not finite
     */
    @Override
    public void characterise(ApplicationSpace space, Partitioner partitioner, ChannelExtractor channels) {
        Objects.requireNonNull(space, "ApplicationSpace");
        Objects.requireNonNull(partitioner, "Partitioner");
        int partitions = partitioner.getNumberOfPartitions();
        if (channels != null && channels.getNumberOfPartitions() != partitions) {
            throw new EventCharacterisationException("ApplicationSpace '" + space.getID() + "': the ChannelExtractor "
                    + "extracted channels of " + channels.getNumberOfPartitions() + " partitions but the Partitioner has "
                    + partitions + " (was it run on this Partitioner?)");
        }
        ArrayList<TrajectoryPrototype> made = new ArrayList<>();
        ArrayList<String> skipped = new ArrayList<>();
        for (int p = 0; p < partitions; p++) {
            List<TrajectorySet> members = members(space, partitioner, p);
            if (members.isEmpty()) {
                skipped.add("partition " + p + " has no member TrajectorySet: not characterised");
                continue;
            }
            Set<String> ids = new TreeSet<>(channels != null ? channels.getRelevantChannels(p)
                    : partitioner.getRelevantChannels(p));
            if (ids.isEmpty()) {
                skipped.add("partition " + p + " has no relevant channel: not characterised");
            }
            for (String id : ids) {
                for (Part part : PARTS) {
                    TrajectoryPrototype proto = prototype(space, p, id, part, members, skipped);
                    if (proto != null) {
                        made.add(proto);
                    }
                }
            }
        }
        CueModel cues = null;
        if (channels != null && channels.getType() == ChannelExtractor.Type.CUE) {
            try {
                cues = CueModel.learn(space, partitioner, channels, skipped);
            } catch (EventCharacterisationException e) {
                throw new EventCharacterisationException("ApplicationSpace '" + space.getID() + "', cue events: "
                        + e.getMessage());
            }
        }
        provenance = Provenance.of(space, partitioner, channels);
        prototypes = made;
        notes = skipped;
        cueModel = cues;
    }

    private static List<TrajectorySet> members(ApplicationSpace space, Partitioner partitioner, int p) {
        List<TrajectorySet> out = new ArrayList<>();
        for (String setID : new TreeSet<>(partitioner.getMembers(p))) {
            TrajectorySet s = space.getTrajectorySet(setID);
            if (s == null) {
                throw new EventCharacterisationException("ApplicationSpace '" + space.getID() + "': partition " + p
                        + " names TrajectorySet '" + setID + "', which the space does not hold (partition it again)");
            }
            out.add(s);
        }
        return out;
    }

    private TrajectoryPrototype prototype(ApplicationSpace space, int p, String id, Part part,
            List<TrajectorySet> members, List<String> skipped) {
        List<GenericTrajectory<?>> parts = new ArrayList<>();
        List<String> missing = new ArrayList<>();
        List<String> empty = new ArrayList<>();
        Class<?> type = null;
        String typeSet = null;
        for (TrajectorySet s : members) {
            GenericTrajectory<?> t = s.getTrajectory(id);
            if (t == null) {
                missing.add(s.getID());
                continue;
            }
            if (type == null) {
                type = t.getType();
                typeSet = s.getID();
            } else if (type != t.getType()) {
                throw new EventCharacterisationException("ApplicationSpace '" + space.getID() + "', channel '" + id
                        + "': " + type.getName() + " in TrajectorySet '" + typeSet + "' but "
                        + t.getType().getName() + " in TrajectorySet '" + s.getID() + "'");
            }
            GenericTrajectory<?> selected = part.select(t);
            if (selected.isEmpty()) {
                empty.add(s.getID());
            } else {
                parts.add(selected);
            }
        }
        String where = "partition " + p + ", channel '" + id + "'";
        if (!missing.isEmpty() && part == PARTS[0]) {
            skipped.add(where + ": missing in TrajectorySets " + IdLists.abbreviate(missing));
        }
        if (!empty.isEmpty()) {
            skipped.add(where + ", " + part + ": no samples in TrajectorySets " + IdLists.abbreviate(empty));
        }
        if (parts.isEmpty()) {
            skipped.add(where + ", " + part + ": no member has data, no prototype");
            return null;
        }
        try {
            return RelativeTimeResampler.isNumeric(type) ? numeric(p, id, part, type, parts)
                    : categorical(p, id, part, type, parts);
        } catch (EventCharacterisationException e) {
            throw new EventCharacterisationException("ApplicationSpace '" + space.getID() + "', " + where + ", "
                    + part + ": " + e.getMessage());
        }
    }

    private NumericPrototype numeric(int p, String id, Part part, Class<?> type, List<GenericTrajectory<?>> parts) {
        List<String> components = RelativeTimeResampler.components(type);
        int n = parts.size();
        int c = components.size();
        double[][] mean = new double[c][resolution];
        double[][] spread = new double[c][resolution];
        double[][][] x = new double[n][][];
        for (int i = 0; i < n; i++) {
            x[i] = RelativeTimeResampler.resampleNumeric(parts.get(i), resolution);
        }
        for (int j = 0; j < c; j++) {
            for (int k = 0; k < resolution; k++) {
                double sum = 0.0;
                for (int i = 0; i < n; i++) {
                    sum += x[i][j][k];
                }
                double m = sum / n;
                double squares = 0.0; // second pass: no cancellation of large means
                for (int i = 0; i < n; i++) {
                    double d = x[i][j][k] - m;
                    squares += d * d;
                }
                mean[j][k] = m;
                spread[j][k] = Math.sqrt(squares / n);
            }
        }
        return new NumericPrototype(p, id, part, type.getCanonicalName(), components, mean, spread, n);
    }

    private CategoricalPrototype categorical(int p, String id, Part part, Class<?> type, List<GenericTrajectory<?>> parts) {
        int n = parts.size();
        String[][] x = new String[n][];
        for (int i = 0; i < n; i++) {
            x[i] = RelativeTimeResampler.resampleCategorical(parts.get(i), resolution);
        }
        String[] mode = new String[resolution];
        double[] frequency = new double[resolution];
        for (int k = 0; k < resolution; k++) {
            TreeMap<String, Integer> counts = new TreeMap<>();
            for (int i = 0; i < n; i++) {
                counts.merge(x[i][k], 1, Integer::sum);
            }
            int best = 0;
            for (Map.Entry<String, Integer> e : counts.entrySet()) {
                if (e.getValue() > best) { // strictly: a tie keeps the value that sorts first
                    best = e.getValue();
                    mode[k] = e.getKey();
                }
            }
            frequency[k] = (double) best / n;
        }
        return new CategoricalPrototype(p, id, part, type.getCanonicalName(), mode, frequency, n);
    }

    /** The prototype of {@code channel} in {@code partition} and {@code part}, if one was made. */
    public Optional<TrajectoryPrototype> prototype(int partition, String channel, Part part) {
        for (TrajectoryPrototype p : prototypes) {
            if (p.partition() == partition && p.channel().equals(channel) && p.part() == part) {
                return Optional.of(p);
            }
        }
        return Optional.empty();
    }

    /** Every prototype, by partition, channel, then part (PRE before POST). */
    public List<TrajectoryPrototype> getPrototypes() {
        return Collections.unmodifiableList(prototypes);
    }

    /** The prototypes of one partition, by channel, then part. */
    public List<TrajectoryPrototype> getPrototypes(int partition) {
        return prototypes.stream().filter(p -> p.partition() == partition).toList();
    }

    /**
     * The distance of {@code set}'s trajectory {@code channel} to that channel's prototype in
     * {@code partition} and {@code part} (see {@link TrajectoryPrototype#distance}).
     *
     * @throws java.util.NoSuchElementException where there is no such prototype
     * @throws EventCharacterisationException   where the set lacks the channel or its part is empty
     */
    public double distance(TrajectorySet set, int partition, String channel, Part part) {
        TrajectoryPrototype proto = prototype(partition, channel, part).orElseThrow(() -> new java.util.NoSuchElementException(
                "no prototype of partition " + partition + ", channel '" + channel + "', " + part));
        GenericTrajectory<?> t = set.getTrajectory(channel);
        if (t == null) {
            throw new EventCharacterisationException("TrajectorySet '" + set.getID() + "' has no channel '" + channel + "'");
        }
        return proto.distance(t);
    }

    /**
     * The cue events and what each foretells (DESIGN 13), learned where the characterisation was
     * made on a CUE ChannelExtractor; empty otherwise, or where no partition had a cue channel.
     */
    public Optional<CueModel> getCueModel() {
        return Optional.ofNullable(cueModel);
    }

    @Override
    public boolean isCharacterised() {
        return provenance != null;
    }

    @Override
    public Provenance getProvenance() {
        if (provenance == null) {
            throw new IllegalStateException("PrototypeEventCharacteriser: nothing characterised yet");
        }
        return provenance;
    }

    @Override
    public Set<String> getCharacterisedChannels() {
        TreeSet<String> ids = new TreeSet<>();
        prototypes.forEach(p -> ids.add(p.channel()));
        return Collections.unmodifiableSet(ids);
    }

    @Override
    public List<String> getNotes() {
        return Collections.unmodifiableList(notes);
    }

    @Override
    public boolean equals(Object o) {
        return this == o || o instanceof PrototypeEventCharacteriser c && resolution == c.resolution
                && Objects.equals(provenance, c.provenance) && prototypes.equals(c.prototypes) && notes.equals(c.notes)
                && Objects.equals(cueModel, c.cueModel);
    }

    @Override
    public int hashCode() {
        return resolution * 31 + prototypes.hashCode();
    }

    @Override
    public String toString() {
        return "PrototypeEventCharacteriser[" + resolution + " points, " + prototypes.size() + " prototypes"
                + (cueModel == null ? "" : ", " + cueModel.getEvents().size() + " cue events")
                + (provenance == null ? "" : ", of '" + provenance.applicationSpace() + "'") + "]";
    }

    @Serial
    private void readObject(ObjectInputStream in) throws IOException, ClassNotFoundException {
        in.defaultReadObject();
        try {
            RESOLUTION.require(resolution);
            if (prototypes == null || notes == null || (provenance == null && !prototypes.isEmpty())) {
                throw new IllegalArgumentException("missing fields");
            }
            prototypes = sorted(prototypes, resolution);
            notes = new ArrayList<>(notes);
        } catch (RuntimeException e) {
            throw new InvalidObjectException("corrupt PrototypeEventCharacteriser: " + e.getMessage());
        }
    }
}
