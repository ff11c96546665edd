package macs.ofai.learning.io.eventCharacteriser;

import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import java.util.TreeMap;
import java.util.TreeSet;

import macs.ofai.learning.characterisation.CueModel;
import macs.ofai.learning.characterisation.CueSpace;
import macs.ofai.learning.characterisation.RelativeTimeResampler;
import macs.ofai.learning.data.types.DataType;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.xml.XmlInput;
import macs.ofai.learning.io.xml.XmlOutput;

/**
 * The {@code <CueModel>} element of a PrototypeEventCharacteriser ({@link CueModel}):
 * <pre>{@code
 * <CueModel threshold="0.5" bandwidth="0.61" unknown="3.2" accuracy="0.97" macroF1="0.95" sets="287">
 *   <CueSpace points="8">
 *     <Channel id="ultrasound front" type="java.lang.Double" numeric="true" components="1" offset="0"/>
 *     <Channel id="behaviour state" type="java.lang.String" numeric="false" components="1" offset="8"/>
 *     <Mean>…</Mean><Scale>…</Scale>                  (one number per numeric feature)
 *   </CueSpace>
 *   <CueEvent number="1">
 *     <Channel>ultrasound front</Channel>
 *     <Outcome partition="1" sets="240"/> <Outcome partition="4" sets="3"/>
 *     <Mode n="120" radius="1.4"><Centre>…</Centre><Values><Value>turn</Value>…</Values></Mode>
 *     <Summary channel="ultrasound front"><Component name="value" mean="2.1" sd="0.4" min="0.3" max="4"/></Summary>
 *     <Summary channel="behaviour state" mode="turn" share="0.8"/>
 *   </CueEvent>
 * </CueModel>
 * }</pre>
 * A threshold of {@code Infinity} is one mode per cue event. Numbers are written as Java writes a
 * double, so that a model reads back equal.
 */
final class CueModelXml {
    private CueModelXml() {
    }

    static void write(CueModel m, XmlOutput out) throws IOException {
        out.start("CueModel").attribute("threshold", Double.toString(m.getModeThreshold()))
                .attribute("bandwidth", Double.toString(m.getBandwidth()))
                .attribute("unknown", Double.toString(m.getUnknownDistance()))
                .attribute("accuracy", Double.toString(m.getValidationAccuracy()))
                .attribute("macroF1", Double.toString(m.getValidationMacroF1()))
                .attribute("sets", Integer.toString(m.getNumberOfSets()));
        CueSpace s = m.getSpace();
        out.start("CueSpace").attribute("points", Integer.toString(s.points()));
        for (CueSpace.Channel c : s.channels()) {
            out.start("Channel").attribute("id", c.id()).attribute("type", c.dataType())
                    .attribute("numeric", Boolean.toString(c.numeric()))
                    .attribute("components", Integer.toString(c.components()))
                    .attribute("offset", Integer.toString(c.offset())).end();
        }
        double[] mean = new double[s.features()];
        double[] scale = new double[s.features()];
        for (int f = 0; f < mean.length; f++) {
            mean[f] = s.mean(f);
            scale[f] = s.scale(f);
        }
        CharacteriserXml.writeDoubles("Mean", mean, out);
        CharacteriserXml.writeDoubles("Scale", scale, out);
        out.end();
        for (CueModel.CueEvent e : m.getEvents()) {
            out.start("CueEvent").attribute("number", Integer.toString(e.number()));
            for (String c : e.channels()) {
                out.element("Channel", c);
            }
            for (var o : e.outcomes().entrySet()) {
                out.start("Outcome").attribute("partition", Integer.toString(o.getKey()))
                        .attribute("sets", Integer.toString(o.getValue())).end();
            }
            for (CueModel.Mode mode : e.modes()) {
                out.start("Mode").attribute("n", Integer.toString(mode.n()))
                        .attribute("radius", Double.toString(mode.radius()));
                CharacteriserXml.writeDoubles("Centre", mode.centre(), out);
                for (String[] values : mode.categories()) {
                    out.start("Values");
                    for (String v : values) {
                        out.element("Value", v);
                    }
                    out.end();
                }
                out.end();
            }
            for (CueModel.ChannelSummary sum : e.summaries()) {
                out.start("Summary").attribute("channel", sum.channel());
                if (sum.numeric()) {
                    for (int k = 0; k < sum.components().size(); k++) {
                        out.start("Component").attribute("name", sum.components().get(k))
                                .attribute("mean", Double.toString(sum.mean()[k]))
                                .attribute("sd", Double.toString(sum.sd()[k]))
                                .attribute("min", Double.toString(sum.min()[k]))
                                .attribute("max", Double.toString(sum.max()[k])).end();
                    }
                } else {
                    out.attribute("mode", sum.mode()).attribute("share", Double.toString(sum.share()));
                }
                out.end();
            }
            out.end();
        }
        out.end();
    }

    /** Reads a {@code <CueModel>} (the reader on its start tag); moves past its end. */
    static CueModel read(XmlInput in) throws StorageException {
        int line = in.line();
        double threshold = number(in, "threshold", true);
        double bandwidth = number(in, "bandwidth", false);
        double unknown = number(in, "unknown", false);
        double accuracy = number(in, "accuracy", false);
        double macroF1 = number(in, "macroF1", false);
        int sets = CharacteriserXml.intAttribute(in, "sets");
        in.requireChild("CueSpace");
        int points = CharacteriserXml.intAttribute(in, "points");
        if (points < 2 || points > RelativeTimeResampler.MAX_POINTS) {
            throw in.error("<CueSpace> points " + points + " outside 2.." + RelativeTimeResampler.MAX_POINTS);
        }
        List<CueSpace.Channel> channels = new ArrayList<>();
        double[] mean = null;
        double[] scale = null;
        int features = 0;
        int categorical = 0;
        while (in.nextChild()) {
            switch (in.name()) {
                case "Channel" -> {
                    String id = CharacteriserXml.id(in, "id", in.attribute("id"));
                    String type = in.attribute("type").strip();
                    DataType<?> dt = CharacteriserXml.dataType(in, type);
                    boolean numeric = RelativeTimeResampler.isNumeric(dt.type());
                    if (!Boolean.toString(numeric).equals(in.attribute("numeric").strip())) {
                        throw in.error("<Channel> '" + id + "': " + type + " is " + (numeric ? "" : "not ") + "numeric");
                    }
                    int components = CharacteriserXml.intAttribute(in, "components");
                    int expected = numeric ? RelativeTimeResampler.components(dt.type()).size() : 1;
                    if (components != expected) {
                        throw in.error("<Channel> '" + id + "': " + components + " components, " + type + " has "
                                + expected);
                    }
                    int offset = CharacteriserXml.intAttribute(in, "offset");
                    channels.add(new CueSpace.Channel(id, type, numeric, components, offset));
                    if (numeric) {
                        features += components * points;
                    } else {
                        categorical++;
                    }
                    in.requireEnd();
                }
                case "Mean" -> mean = CharacteriserXml.readDoubles(in, features);
                case "Scale" -> scale = CharacteriserXml.readDoubles(in, features);
                default -> throw in.error("expected <Channel>, <Mean> or <Scale>, found <" + in.name() + ">");
            }
        }
        if (channels.isEmpty() || mean == null || scale == null) {
            throw in.error("<CueSpace> needs its <Channel>s, <Mean> and <Scale>");
        }
        CueSpace space;
        try {
            space = CueSpace.of(channels, points, mean, scale);
        } catch (IllegalArgumentException e) {
            throw in.error("<CueSpace>: " + e.getMessage());
        }
        List<CueModel.CueEvent> events = new ArrayList<>();
        while (in.nextChild()) {
            if (!in.name().equals("CueEvent")) {
                throw in.error("expected <CueEvent>, found <" + in.name() + ">");
            }
            events.add(event(in, space, features, categorical, points));
        }
        try {
            return CueModel.of(space, events, threshold, bandwidth, unknown, accuracy, macroF1, sets);
        } catch (IllegalArgumentException e) {
            throw new StorageException(in.file(), line, "<CueModel>: " + e.getMessage());
        }
    }

    private static CueModel.CueEvent event(XmlInput in, CueSpace space, int features, int categorical, int points)
            throws StorageException {
        int line = in.line();
        int number = CharacteriserXml.intAttribute(in, "number");
        TreeSet<String> channels = new TreeSet<>();
        TreeMap<Integer, Integer> outcomes = new TreeMap<>();
        List<CueModel.Mode> modes = new ArrayList<>();
        List<CueModel.ChannelSummary> summaries = new ArrayList<>();
        while (in.nextChild()) {
            switch (in.name()) {
                case "Channel" -> channels.add(CharacteriserXml.id(in, "<Channel>", in.text()));
                case "Outcome" -> {
                    int p = CharacteriserXml.intAttribute(in, "partition");
                    int n = CharacteriserXml.intAttribute(in, "sets");
                    if (p < 0 || n < 1 || outcomes.put(p, n) != null) {
                        throw in.error("<Outcome> partition " + p + ", " + n + " sets: a partition ≥ 0 once, at least 1 set");
                    }
                    in.requireEnd();
                }
                case "Mode" -> {
                    int n = CharacteriserXml.intAttribute(in, "n");
                    double radius = number(in, "radius", false);
                    in.requireChild("Centre");
                    double[] centre = CharacteriserXml.readDoubles(in, features);
                    List<String[]> values = new ArrayList<>();
                    while (in.nextChild()) {
                        if (!in.name().equals("Values")) {
                            throw in.error("expected <Values>, found <" + in.name() + ">");
                        }
                        List<String> v = new ArrayList<>();
                        while (in.nextChild()) {
                            if (!in.name().equals("Value")) {
                                throw in.error("expected <Value>, found <" + in.name() + ">");
                            }
                            v.add(in.text());
                        }
                        if (v.size() != points) {
                            throw in.error("<Values> holds " + v.size() + " values, expected " + points);
                        }
                        values.add(v.toArray(String[]::new));
                    }
                    if (values.size() != categorical) {
                        throw in.error("<Mode> has " + values.size() + " <Values>, the space " + categorical
                                + " categorical channels");
                    }
                    try {
                        modes.add(new CueModel.Mode(centre, values.toArray(String[][]::new), radius, n));
                    } catch (IllegalArgumentException e) {
                        throw in.error("<Mode>: " + e.getMessage());
                    }
                }
                case "Summary" -> summaries.add(summary(in, space));
                default -> throw in.error("expected <Channel>, <Outcome>, <Mode> or <Summary>, found <" + in.name() + ">");
            }
        }
        try {
            return new CueModel.CueEvent(number, channels, outcomes, modes, summaries);
        } catch (IllegalArgumentException e) {
            throw new StorageException(in.file(), line, "<CueEvent>: " + e.getMessage());
        }
    }

    private static CueModel.ChannelSummary summary(XmlInput in, CueSpace space) throws StorageException {
        String channel = CharacteriserXml.id(in, "channel", in.attribute("channel"));
        if (!space.channelIDs().contains(channel)) {
            throw in.error("<Summary> of '" + channel + "', which is not a channel of the cue space");
        }
        String mode = in.optionalAttribute("mode");
        List<String> names = new ArrayList<>();
        List<double[]> v = new ArrayList<>();
        double share = 0;
        if (mode != null) {
            share = number(in, "share", false);
            in.requireEnd();
        } else {
            while (in.nextChild()) {
                if (!in.name().equals("Component")) {
                    throw in.error("expected <Component>, found <" + in.name() + ">");
                }
                names.add(in.attribute("name"));
                v.add(new double[] {number(in, "mean", false), number(in, "sd", false), number(in, "min", false),
                        number(in, "max", false)});
                in.requireEnd();
            }
        }
        int k = v.size();
        double[][] cols = new double[4][k];
        for (int j = 0; j < k; j++) {
            for (int c = 0; c < 4; c++) {
                cols[c][j] = v.get(j)[c];
            }
        }
        return new CueModel.ChannelSummary(channel, names, cols[0], cols[1], cols[2], cols[3], mode, share);
    }

    /** A double attribute; infinity only where {@code infinite} allows it, never NaN. */
    private static double number(XmlInput in, String name, boolean infinite) throws StorageException {
        String text = in.attribute(name).strip();
        if (infinite && text.equals("Infinity")) {
            return Double.POSITIVE_INFINITY;
        }
        double v = in.parseDouble(text, in.name());
        if (Double.isNaN(v) || Double.isInfinite(v) && !(infinite && v > 0)) {
            throw in.error("<" + in.name() + "> attribute " + name + " is not a finite number: '" + text + "'");
        }
        return v;
    }
}
