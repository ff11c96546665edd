package macs.ofai.learning.data.types;

/** Parsing of the {@code key=value key=value} string forms of the composite data types. */
final class Fields {
    private Fields() {
    }

    /** The values of the named keys, in that order; every key exactly once, nothing else. */
    static String[] parse(String s, String type, String... keys) {
        if (s == null) {
            throw new IllegalArgumentException("not a " + type + ": null");
        }
        String[] out = new String[keys.length];
        for (String token : s.strip().split("\\s+")) {
            int eq = token.indexOf('=');
            if (eq <= 0) {
                throw new IllegalArgumentException("not a " + type + ": '" + s + "' (expected key=value pairs "
                        + String.join(", ", keys) + ")");
            }
            String key = token.substring(0, eq);
            int k = indexOf(keys, key);
            if (k < 0) {
                throw new IllegalArgumentException("not a " + type + ": unknown field '" + key + "' in '" + s + "'");
            }
            if (out[k] != null) {
                throw new IllegalArgumentException("not a " + type + ": field '" + key + "' twice in '" + s + "'");
            }
            out[k] = token.substring(eq + 1);
        }
        for (int k = 0; k < keys.length; k++) {
            if (out[k] == null) {
                throw new IllegalArgumentException("not a " + type + ": field '" + keys[k] + "' missing in '" + s + "'");
            }
        }
        return out;
    }

    private static int indexOf(String[] keys, String key) {
        for (int i = 0; i < keys.length; i++) {
            if (keys[i].equals(key)) {
                return i;
            }
        }
        return -1;
    }

    static double number(String v, String type, String key) {
        double d = macs.ofai.learning.data.PlainNumbers.parseDouble(v);
        if (Double.isNaN(d)) {
            throw new IllegalArgumentException(type + ": field '" + key + "' is not a finite plain decimal number: '"
                    + v + "'");
        }
        return d;
    }

    static int rgb(String v, int shift) {
        if (!v.matches("[0-9a-fA-F]{6}")) {
            throw new IllegalArgumentException("ColorBlob: rgb must be six hex digits, not '" + v + "'");
        }
        return (Integer.parseInt(v, 16) >> shift) & 0xFF;
    }

    /** The shortest form that reads back to the same double. */
    static String format(double d) {
        return Double.toString(d);
    }
}
