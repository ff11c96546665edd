package macs.ofai.learning.io.eventCharacteriser;

import java.io.IOException;
import java.util.ArrayList;
import java.util.List;

import macs.ofai.learning.characterisation.Provenance;
import macs.ofai.learning.data.Identifiers;
import macs.ofai.learning.data.types.DataType;
import macs.ofai.learning.data.types.DataTypeRegistry;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.xml.XmlInput;
import macs.ofai.learning.io.xml.XmlOutput;

/**
 * The parts the stored forms of the event characterisers share: provenance, notes, arrays of
 * doubles (one element, values separated by single spaces, each in the shortest form that reads
 * back to the same double), and data type names checked against the {@link DataTypeRegistry}.
 */
final class CharacteriserXml {
    /** Room for one stored double: the longest shortest form ("-2.2250738585072014E-308") and a space. */
    static final int CHARS_PER_NUMBER = 32;

    private CharacteriserXml() {
    }

    static void writeProvenance(Provenance p, XmlOutput out) throws IOException {
        out.start("Provenance");
        out.element("ApplicationSpace", p.applicationSpace());
        out.element("PartitionerName", p.partitionerName());
        out.element("PartitionerClass", p.partitionerClass());
        out.element("Part", p.part());
        out.element("ChannelExtractorName", p.channelExtractorName());
        out.element("ChannelExtractorClass", p.channelExtractorClass());
        out.element("ChannelExtractorType", p.channelExtractorType());
        out.element("NumberOfPartitions", p.numberOfPartitions());
        out.element("NumberOfSets", p.numberOfSets());
        out.end();
    }

    /** Reads {@code <Provenance>}, on whose start tag {@code in} is; moves past its end. */
    static Provenance readProvenance(XmlInput in) throws StorageException {
        in.requireChild("ApplicationSpace");
        String space = in.text();
        in.requireChild("PartitionerName");
        String partitionerName = in.text();
        in.requireChild("PartitionerClass");
        String partitionerClass = in.text();
        in.requireChild("Part");
        String part = in.text();
        in.requireChild("ChannelExtractorName");
        String extractorName = in.text();
        in.requireChild("ChannelExtractorClass");
        String extractorClass = in.text();
        in.requireChild("ChannelExtractorType");
        String extractorType = in.text();
        in.requireChild("NumberOfPartitions");
        int partitions = in.intText();
        in.requireChild("NumberOfSets");
        int sets = in.intText();
        in.requireEnd();
        try {
            return new Provenance(space, partitionerName, partitionerClass, part, extractorName, extractorClass,
                    extractorType, partitions, sets);
        } catch (IllegalArgumentException e) {
            throw in.error("<Provenance>: " + e.getMessage());
        }
    }

    static void writeNotes(List<String> notes, XmlOutput out) throws IOException {
        out.start("Notes");
        for (String n : notes) {
            out.element("Note", n);
        }
        out.end();
    }

    /** Reads {@code <Notes>}, on whose start tag {@code in} is; moves past its end. */
    static List<String> readNotes(XmlInput in) throws StorageException {
        List<String> notes = new ArrayList<>();
        while (in.nextChild()) {
            if (!in.name().equals("Note")) {
                throw in.error("expected <Note> in <Notes>, found <" + in.name() + ">");
            }
            notes.add(in.text());
        }
        return notes;
    }

    static void writeDoubles(String name, double[] values, XmlOutput out) throws IOException {
        StringBuilder b = new StringBuilder(values.length * 20);
        for (int i = 0; i < values.length; i++) {
            if (Double.isNaN(values[i])) {
                throw new StorageException(out.file(), -1, "<" + name + ">: NaN cannot be stored");
            }
            if (i > 0) {
                b.append(' ');
            }
            b.append(values[i]);
        }
        out.element(name, b.toString());
    }

    /**
     * Reads the doubles of the current element (on its start tag); moves past its end.
     *
     * @param expected the number of values there must be, or -1 for any
     */
    static double[] readDoubles(XmlInput in, int expected) throws StorageException {
        return readDoubles(in, expected, expected);
    }

    /**
     * As {@link #readDoubles(XmlInput, int)}, where the element may hold at most {@code most}
     * numbers (its text at most {@value #CHARS_PER_NUMBER} characters a number).
     */
    static double[] readDoubles(XmlInput in, int expected, long most) throws StorageException {
        String name = in.name();
        String text = in.text(Math.max(most, 0) * CHARS_PER_NUMBER + 64).strip();
        String[] tokens = text.isEmpty() ? new String[0] : text.split("\\s+");
        if (expected >= 0 && tokens.length != expected) {
            throw in.error("<" + name + "> holds " + tokens.length + " numbers, expected " + expected);
        }
        double[] v = new double[tokens.length];
        for (int i = 0; i < tokens.length; i++) {
            v[i] = in.parseDouble(tokens[i], name);
            if (!Double.isFinite(v[i])) {
                throw in.error("<" + name + ">: value " + (i + 1) + " is not finite: " + tokens[i]);
            }
        }
        return v;
    }

    /** The registered data type of that canonical name, or a StorageException naming it. */
    static DataType<?> dataType(XmlInput in, String name) throws StorageException {
        return DataTypeRegistry.getDefault().forName(name).orElseThrow(() -> in.error("data type '" + name
                + "' is not registered (known: " + DataTypeRegistry.getDefault().names() + ")"));
    }

    /** {@code id}, a channel's or set's ID, where it obeys {@link Identifiers}; else a StorageException. */
    static String id(XmlInput in, String what, String id) throws StorageException {
        try {
            return Identifiers.check(what, id);
        } catch (IllegalArgumentException e) {
            throw in.error(e.getMessage());
        }
    }

    /** The int value of attribute {@code name}, or a StorageException naming it. */
    static int intAttribute(XmlInput in, String name) throws StorageException {
        String v = in.attribute(name);
        try {
            return macs.ofai.learning.data.PlainNumbers.parseInt(v);
        } catch (NumberFormatException e) {
            throw in.error("<" + in.name() + "> attribute " + name + " is not an integer: '" + v + "'");
        }
    }
}
