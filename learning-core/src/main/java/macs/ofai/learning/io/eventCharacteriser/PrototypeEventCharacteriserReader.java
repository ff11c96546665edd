package macs.ofai.learning.io.eventCharacteriser;

import java.util.ArrayList;
import java.util.List;
import java.util.Set;

import macs.ofai.learning.characterisation.CategoricalPrototype;
import macs.ofai.learning.characterisation.CueModel;
import macs.ofai.learning.characterisation.EventCharacteriser;
import macs.ofai.learning.characterisation.NumericPrototype;
import macs.ofai.learning.characterisation.PrototypeEventCharacteriser;
import macs.ofai.learning.characterisation.Provenance;
import macs.ofai.learning.characterisation.RelativeTimeResampler;
import macs.ofai.learning.characterisation.TrajectoryPrototype;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.data.types.DataType;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.xml.XmlInput;

/**
 * Reads what {@link PrototypeEventCharacteriserWriter} stored (see its format). Every prototype is
 * checked as its constructor checks it (shapes, finite values, spreads &ge; 0, frequencies in
 * (0, 1]); a data type must be registered and a numeric type's components must be the ones
 * {@link RelativeTimeResampler#components} gives it. Faults name file and line.
 */
public final class PrototypeEventCharacteriserReader implements EventCharacteriserReader {

    @Override
    public Set<Class<? extends EventCharacteriser>> getHandledClasses() {
        return Set.of(PrototypeEventCharacteriser.class);
    }

    @Override
    public EventCharacteriser read(String className, XmlInput in, ApplicationSpace space) throws StorageException {
        in.requireChild("Resolution");
        int resolution = in.intText();
        if (resolution < 2 || resolution > RelativeTimeResampler.MAX_POINTS) {
            throw in.error("<Resolution> " + resolution + " outside 2.." + RelativeTimeResampler.MAX_POINTS);
        }
        in.requireChild("Notes");
        List<String> notes = CharacteriserXml.readNotes(in);
        if (!in.nextChild()) {
            try {
                PrototypeEventCharacteriser c = new PrototypeEventCharacteriser(resolution);
                if (!notes.isEmpty()) {
                    throw in.error("notes without a characterisation");
                }
                return c;
            } catch (IllegalArgumentException e) {
                throw in.error(e.getMessage());
            }
        }
        if (!in.name().equals("Provenance")) {
            throw in.error("expected <Provenance>, found <" + in.name() + ">");
        }
        Provenance provenance = CharacteriserXml.readProvenance(in);
        in.requireChild("Prototypes");
        List<TrajectoryPrototype> prototypes = new ArrayList<>();
        prototypes(in, resolution, prototypes);
        CueModel cueModel = null;
        if (in.nextChild()) {
            if (!in.name().equals("CueModel")) {
                throw in.error("expected <CueModel> or the end, found <" + in.name() + ">");
            }
            cueModel = CueModelXml.read(in);
            in.requireEnd();
        }
        try {
            return PrototypeEventCharacteriser.of(resolution, provenance, prototypes, notes, cueModel);
        } catch (IllegalArgumentException e) {
            throw in.error(e.getMessage());
        }
    }

    private static void prototypes(XmlInput in, int resolution, List<TrajectoryPrototype> prototypes)
            throws StorageException {
        while (in.nextChild()) {
            String element = in.name();
            int line = in.line();
            int partition = CharacteriserXml.intAttribute(in, "partition");
            String channel = CharacteriserXml.id(in, "channel", in.attribute("channel"));
            Part part;
            try {
                part = Part.valueOf(in.attribute("part").strip());
            } catch (IllegalArgumentException e) {
                throw in.error("<" + element + "> attribute part is not PRE, POST, DURING or COMPLETE: '"
                        + in.attribute("part") + "'");
            }
            String type = in.attribute("type").strip();
            DataType<?> dataType = CharacteriserXml.dataType(in, type);
            int n = CharacteriserXml.intAttribute(in, "n");
            try {
                prototypes.add(switch (element) {
                    case "NumericPrototype" -> numeric(in, partition, channel, part, dataType, n, resolution);
                    case "CategoricalPrototype" -> categorical(in, partition, channel, part, dataType, n, resolution);
                    default -> throw in.error("expected <NumericPrototype> or <CategoricalPrototype>, found <"
                            + element + ">");
                });
            } catch (IllegalArgumentException e) {
                throw new StorageException(in.file(), line, "<" + element + "> of '" + channel + "': " + e.getMessage());
            }
        }
    }

    private static NumericPrototype numeric(XmlInput in, int partition, String channel, Part part, DataType<?> type,
            int n, int resolution) throws StorageException {
        if (!RelativeTimeResampler.isNumeric(type.type())) {
            throw in.error("<NumericPrototype> of '" + channel + "' has the categorical type " + type.name());
        }
        List<String> expected = RelativeTimeResampler.components(type.type());
        List<String> names = new ArrayList<>();
        List<double[]> mean = new ArrayList<>();
        List<double[]> spread = new ArrayList<>();
        while (in.nextChild()) {
            if (!in.name().equals("Component")) {
                throw in.error("expected <Component>, found <" + in.name() + ">");
            }
            names.add(in.attribute("name"));
            in.requireChild("Mean");
            mean.add(CharacteriserXml.readDoubles(in, resolution));
            in.requireChild("Spread");
            spread.add(CharacteriserXml.readDoubles(in, resolution));
            in.requireEnd();
        }
        if (!names.equals(expected)) {
            throw in.error("<NumericPrototype> of '" + channel + "' has components " + names + ", but "
                    + type.name() + " has " + expected);
        }
        return new NumericPrototype(partition, channel, part, type.name(), names, mean.toArray(double[][]::new),
                spread.toArray(double[][]::new), n);
    }

    private static CategoricalPrototype categorical(XmlInput in, int partition, String channel, Part part,
            DataType<?> type, int n, int resolution) throws StorageException {
        List<String> mode = new ArrayList<>();
        List<Double> frequency = new ArrayList<>();
        while (in.nextChild()) {
            if (!in.name().equals("Point")) {
                throw in.error("expected <Point>, found <" + in.name() + ">");
            }
            in.requireChild("Mode");
            String m = in.text();
            try {
                type.parse(m); // a stored mode must be a value of its type
            } catch (IllegalArgumentException e) {
                throw in.error("<Mode> '" + m + "' is not a " + type.name() + ": " + e.getMessage());
            }
            mode.add(m);
            in.requireChild("Frequency");
            frequency.add(in.doubleText());
            in.requireEnd();
        }
        if (mode.size() != resolution) {
            throw in.error("<CategoricalPrototype> of '" + channel + "' has " + mode.size() + " points, expected "
                    + resolution);
        }
        return new CategoricalPrototype(partition, channel, part, type.name(), mode.toArray(String[]::new),
                frequency.stream().mapToDouble(Double::doubleValue).toArray(), n);
    }
}
