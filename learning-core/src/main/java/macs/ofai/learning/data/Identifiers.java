package macs.ofai.learning.data;

import java.nio.charset.StandardCharsets;
import java.text.Normalizer;
import java.util.Locale;

/**
 * The rules every ID of the learning architecture obeys (ApplicationSpacesModule, ApplicationSpace,
 * TrajectorySet and GenericTrajectory IDs, names of stored derived objects): checked where an ID
 * enters — constructors, deserialisation, file readers, the RMI interfaces — so that no stored ID
 * can later break a folder name, a line of a text output, or look like another one.
 *
 * <p>An ID is valid when it
 * <ul>
 * <li>is not blank and takes at most {@value #MAX_UTF8_BYTES} bytes in UTF-8;</li>
 * <li>holds no control character: no C0 or C1 control (NUL, TAB, CR, LF, ESC, DEL, …), no line or
 * paragraph separator (U+2028, U+2029), no bidirectional formatting character (U+061C, U+200E,
 * U+200F, U+202A–U+202E, U+2066–U+2069, which make an ID display as another), and no unpaired
 * surrogate;</li>
 * <li>is in Unicode normalisation form C (NFC). {@link #normalize} turns any other form into NFC,
 * so {@code "café"} typed with a combining accent (NFD) and with a precomposed {@code é} are one
 * ID; constructors normalise, a serialised object or a stored file whose ID is not NFC is
 * normalised by its reader or refused where it cannot be ({@link #check}).</li>
 * </ul>
 * IDs that differ only in case ({@code "ts01"}, {@code "TS01"}) stay distinct IDs, but may not be
 * held side by side in one container (a space's TrajectorySets, a set's trajectories, a module's
 * spaces): on a case-insensitive file system their folders would be one. {@link #foldKey} is the
 * key such containers compare; {@link #requireNoFoldCollision} the check.
 */
public final class Identifiers {
    /** The longest ID, in UTF-8 bytes (that is also the longest folder name an ID may need unencoded). */
    public static final int MAX_UTF8_BYTES = 200;

    private Identifiers() {
    }

    /**
     * The NFC form of {@code id}, checked.
     *
     * @param kind what the ID names, for the message ("TrajectorySet ID")
     * @throws IdentifierException if {@code id} is null, blank, too long, or holds a refused character
     */
    public static String normalize(String kind, String id) {
        if (id == null) {
            throw new IdentifierException(kind + " is missing (null)");
        }
        String n = Normalizer.isNormalized(id, Normalizer.Form.NFC) ? id : Normalizer.normalize(id, Normalizer.Form.NFC);
        return check(kind, n);
    }

    /**
     * {@code id} itself where it is valid and already NFC (for deserialised and stored IDs that
     * cannot be renamed where they are read).
     *
     * @throws IdentifierException otherwise, naming the first refused character and its position
     */
    public static String check(String kind, String id) {
        if (id == null) {
            throw new IdentifierException(kind + " is missing (null)");
        }
        if (id.isBlank()) {
            throw new IdentifierException(kind + " '" + id + "' is blank");
        }
        for (int i = 0; i < id.length(); i++) {
            char c = id.charAt(i);
            if (Character.isHighSurrogate(c) && i + 1 < id.length() && Character.isLowSurrogate(id.charAt(i + 1))) {
                i++;
                continue;
            }
            if (isRefused(c)) {
                throw new IdentifierException(kind + " '" + printable(id) + "' holds " + describe(c)
                        + " at position " + i + " (IDs may hold no control, line-breaking or bidirectional"
                        + " formatting character)");
            }
        }
        int bytes = id.getBytes(StandardCharsets.UTF_8).length;
        if (bytes > MAX_UTF8_BYTES) {
            throw new IdentifierException(kind + " '" + printable(id) + "' is too long: " + bytes
                    + " bytes in UTF-8, at most " + MAX_UTF8_BYTES);
        }
        if (!Normalizer.isNormalized(id, Normalizer.Form.NFC)) {
            throw new IdentifierException(kind + " '" + printable(id) + "' is not in Unicode normalisation form C"
                    + " (NFC); its NFC form is '" + Normalizer.normalize(id, Normalizer.Form.NFC) + "'");
        }
        return id;
    }

    /** Whether {@code id} is valid and NFC ({@link #check} would return it). */
    public static boolean isValid(String id) {
        try {
            check("ID", id);
            return true;
        } catch (IdentifierException e) {
            return false;
        }
    }

    private static boolean isRefused(char c) {
        return Character.isISOControl(c)
                || c == '\u2028' || c == '\u2029'
                || c == '\u061C' || c == '\u200E' || c == '\u200F'
                || (c >= '\u202A' && c <= '\u202E') || (c >= '\u2066' && c <= '\u2069')
                || Character.isSurrogate(c);
    }

    private static String describe(char c) {
        String kind = Character.isSurrogate(c) ? "an unpaired surrogate" : "the character";
        return kind + String.format(" U+%04X", (int) c);
    }

    /**
     * {@code id} with every refused character shown as {@code \}{@code uXXXX}, shortened to 80
     * characters: safe to put in a message or a line of text.
     */
    public static String printable(String id) {
        if (id == null) {
            return "null";
        }
        StringBuilder b = new StringBuilder(Math.min(id.length(), 90));
        for (int i = 0; i < id.length() && b.length() < 80; i++) {
            char c = id.charAt(i);
            boolean pair = Character.isHighSurrogate(c) && i + 1 < id.length() && Character.isLowSurrogate(id.charAt(i + 1));
            if (pair) {
                b.append(c).append(id.charAt(++i));
            } else if (isRefused(c)) {
                b.append(String.format("\\u%04X", (int) c));
            } else {
                b.append(c);
            }
        }
        if (b.length() >= 80 && id.length() > 80) {
            b.setLength(77);
            b.append("...");
        }
        return b.toString();
    }

    /**
     * The key under which IDs that differ only in case compare equal: the NFC form upper-cased and
     * then lower-cased in the root locale (so that {@code "STRASSE"}, {@code "Straße"} and
     * {@code "strasse"} share one key, as they would on a case-insensitive file system).
     */
    public static String foldKey(String id) {
        boolean ascii = true;
        for (int i = 0; i < id.length() && ascii; i++) {
            ascii = id.charAt(i) < 0x80;
        }
        if (ascii) {
            return id.toLowerCase(Locale.ROOT);
        }
        String n = Normalizer.normalize(id, Normalizer.Form.NFC);
        return Normalizer.normalize(n.toUpperCase(Locale.ROOT).toLowerCase(Locale.ROOT), Normalizer.Form.NFC);
    }

    /**
     * Checks that {@code id} may join the IDs held in {@code index} (fold key to ID, as
     * {@link #foldKey} gives it): either it is one of them (a replacement), or none of them has
     * its fold key.
     *
     * @param container what holds them, for the message ("ApplicationSpace 'lift'")
     * @throws IdentifierException naming both IDs where they differ only in case
     */
    public static void requireNoFoldCollision(String kind, String id, java.util.Map<String, String> index,
            String container) {
        String other = index.get(foldKey(id));
        if (other != null && !other.equals(id)) {
            throw new IdentifierException(kind + " '" + printable(id) + "' differs from '" + printable(other)
                    + "' of " + container + " only in case: the two would share one folder on a"
                    + " case-insensitive file system (rename one)");
        }
    }
}
