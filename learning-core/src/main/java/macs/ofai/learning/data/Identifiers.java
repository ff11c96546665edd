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
 * U+200F, U+202A–U+202E, U+2066–U+2069, which make an ID display as another), no other
 * default-ignorable code point (Unicode's Default_Ignorable_Code_Point: the soft hyphen U+00AD,
 * the zero-width space U+200B, the word joiner and invisible operators U+2060–U+206F, U+FEFF, tag
 * characters U+E0000–U+E0FFF, …: invisible, they would make "U+200B ts01" look like "ts01")
 * except the three that scripts and emoji need — the zero-width (non-)joiner U+200C, U+200D and
 * the variation selectors U+FE00–U+FE0F — which {@link #foldKey} passes over, so that an ID with
 * a joiner cannot be held beside the same ID without; and no unpaired surrogate;</li>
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
        for (int i = 0; i < id.length(); ) {
            int c = id.codePointAt(i);
            if (isRefused(c)) {
                throw new IdentifierException(kind + " '" + printable(id) + "' holds " + describe(c)
                        + " at position " + i + " (IDs may hold no control, line-breaking, bidirectional"
                        + " formatting or invisible (default-ignorable) character)");
            }
            i += Character.charCount(c);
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

    /** Whether code point {@code c} (an unpaired surrogate where {@code codePointAt} gave one) is refused. */
    private static boolean isRefused(int c) {
        return Character.isISOControl(c)
                || c == 0x2028 || c == 0x2029
                || (c >= Character.MIN_SURROGATE && c <= Character.MAX_SURROGATE)
                || isDefaultIgnorable(c);
    }

    /**
     * Unicode's Default_Ignorable_Code_Point (DerivedCoreProperties.txt, stable since Unicode 5.1):
     * characters that render as nothing. Includes the bidirectional formatting characters.
     */
    static boolean isDefaultIgnorable(int c) {
        return !isJoinerOrSelector(c) && isDefaultIgnorableCodePoint(c);
    }

    /** The default-ignorable code points that IDs may hold: U+200C, U+200D, U+FE00–U+FE0F. */
    private static boolean isJoinerOrSelector(int c) {
        return c == 0x200C || c == 0x200D || (c >= 0xFE00 && c <= 0xFE0F);
    }

    private static boolean isDefaultIgnorableCodePoint(int c) {
        return c == 0x00AD || c == 0x034F || c == 0x061C || c == 0x115F || c == 0x1160
                || c == 0x17B4 || c == 0x17B5 || (c >= 0x180B && c <= 0x180F)
                || (c >= 0x200B && c <= 0x200F) || (c >= 0x202A && c <= 0x202E) || (c >= 0x2060 && c <= 0x206F)
                || c == 0x3164 || (c >= 0xFE00 && c <= 0xFE0F) || c == 0xFEFF || c == 0xFFA0
                || (c >= 0xFFF0 && c <= 0xFFF8) || (c >= 0x1BCA0 && c <= 0x1BCA3) || (c >= 0x1D173 && c <= 0x1D17A)
                || (c >= 0xE0000 && c <= 0xE0FFF);
    }

    private static String describe(int c) {
        String kind = c >= Character.MIN_SURROGATE && c <= Character.MAX_SURROGATE ? "an unpaired surrogate"
                : "the character";
        return kind + String.format(" U+%04X", c);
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
        for (int i = 0; i < id.length() && b.length() < 80; ) {
            int c = id.codePointAt(i);
            if (isRefused(c)) {
                b.append(String.format("\\u%04X", c));
            } else {
                b.appendCodePoint(c);
            }
            i += Character.charCount(c);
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
     * {@code "strasse"} share one key, as they would on a case-insensitive file system), without
     * the invisible joiners and variation selectors an ID may hold (so that an ID cannot be held
     * beside its look-alike).
     */
    public static String foldKey(String id) {
        boolean ascii = true;
        for (int i = 0; i < id.length() && ascii; i++) {
            ascii = id.charAt(i) < 0x80;
        }
        if (ascii) {
            return id.toLowerCase(Locale.ROOT);
        }
        StringBuilder visible = new StringBuilder(id.length());
        id.codePoints().filter(c -> !isJoinerOrSelector(c)).forEach(visible::appendCodePoint);
        String n = Normalizer.normalize(visible, Normalizer.Form.NFC);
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
                    + "' of " + container + " only in case (or in an invisible joiner): the two would share one"
                    + " folder on a case-insensitive file system, or look alike (rename one)");
        }
    }
}
