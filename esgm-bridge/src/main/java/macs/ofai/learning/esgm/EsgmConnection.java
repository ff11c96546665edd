package macs.ofai.learning.esgm;

import java.util.Objects;

import org.omg.CORBA.ORB;
import org.omg.CORBA.SystemException;
import org.omg.CosNaming.NamingContextExt;
import org.omg.CosNaming.NamingContextExtHelper;
import org.omg.CosNaming.NamingContextPackage.CannotProceed;
import org.omg.CosNaming.NamingContextPackage.InvalidName;
import org.omg.CosNaming.NamingContextPackage.NotFound;

import macs.ofai.esgm.EntityStructureGenerationModule;
import macs.ofai.esgm.EntityStructureGenerationModuleHelper;
import macs.ofai.esgm.PullResult;
import macs.ofai.esgm.StreamInfo;
import macs.ofai.esgm.UnknownStream;
import macs.ofai.learning.esgm.iiop.IiopTransport;

/**
 * A client's handle on one ESGM, found either through a URL ({@code corbaloc::host:port/Key},
 * {@code corbaname::host:port#Name} or an {@code IOR:}) or through a naming service (its corbaloc
 * URL and the name the ESGM is bound under).
 *
 * <p>The reference is resolved on first use and again after {@link #invalidate()}: a restarted
 * ESGM, or one rebound in the naming service, is found anew. Every failure to reach the ESGM is an
 * {@link EsgmUnavailableException} naming the location and the call; how long a call may take is
 * the ORB's (see {@link EsgmOrbs#clientProperties}). Not thread-safe: one thread pulls.
 */
public final class EsgmConnection {

    private final ORB orb;
    private final String url;
    private final String namingService;
    private final String name;
    private EntityStructureGenerationModule esgm;

    private EsgmConnection(ORB orb, String url, String namingService, String name) {
        this.orb = Objects.requireNonNull(orb, "orb");
        this.url = url;
        this.namingService = namingService;
        this.name = name;
    }

    /** The ESGM at {@code url} (corbaloc, corbaname or IOR). */
    public static EsgmConnection atUrl(ORB orb, String url) {
        return new EsgmConnection(orb, IiopTransport.giop12ForSsliop(Objects.requireNonNull(url, "url")), null, null);
    }

    /** The ESGM bound as {@code name} in the naming service at {@code namingServiceUrl}. */
    public static EsgmConnection inNamingService(ORB orb, String namingServiceUrl, String name) {
        return new EsgmConnection(orb, null, IiopTransport.giop12ForSsliop(Objects.requireNonNull(namingServiceUrl,
                "naming service")), Objects.requireNonNull(name, "name"));
    }

    /** Where the ESGM is looked for, for messages. */
    public String location() {
        return url != null ? url : "'" + name + "' in naming service " + namingService;
    }

    /** Forgets the reference, so that the next call resolves the location again. */
    public void invalidate() {
        esgm = null;
    }

    private EntityStructureGenerationModule esgm() throws EsgmUnavailableException {
        if (esgm == null) {
            esgm = resolve();
        }
        return esgm;
    }

    /** Resolves the location; a CORBA failure is left to the caller, which knows what it was doing. */
    private EntityStructureGenerationModule resolve() throws EsgmUnavailableException {
        try {
            org.omg.CORBA.Object o;
            if (url != null) {
                o = orb.string_to_object(url);
            } else {
                NamingContextExt nc = NamingContextExtHelper.narrow(orb.string_to_object(namingService));
                o = nc.resolve_str(name);
            }
            if (o == null) {
                throw new EsgmUnavailableException(location(), "the location names no object", null);
            }
            return EntityStructureGenerationModuleHelper.narrow(o);
        } catch (NotFound | CannotProceed | InvalidName e) {
            throw new EsgmUnavailableException(location(), "not bound in the naming service ("
                    + e.getClass().getSimpleName() + ")", e);
        }
    }

    private EsgmUnavailableException unavailable(String doing, SystemException e) {
        return new EsgmUnavailableException(location(), doing + " failed: " + describe(e), e);
    }

    /** A CORBA system exception in words: its kind, minor code and completion status. */
    static String describe(SystemException e) {
        String kind = e.getClass().getSimpleName();
        String what = switch (kind) {
            case "TIMEOUT" -> "no reply in time (TIMEOUT)";
            case "TRANSIENT" -> "cannot connect (TRANSIENT)";
            case "COMM_FAILURE" -> "connection lost (COMM_FAILURE)";
            case "OBJECT_NOT_EXIST" -> "no such object there (OBJECT_NOT_EXIST)";
            case "BAD_PARAM" -> "not a usable reference or not an ESGM (BAD_PARAM)";
            default -> kind;
        };
        String msg = e.getMessage();
        return what + (msg != null && !msg.isBlank() ? ": " + msg.strip() : "");
    }

    /** The streams the ESGM offers. */
    public StreamInfo[] listStreams() throws EsgmUnavailableException {
        try {
            return esgm().list_streams();
        } catch (SystemException e) {
            invalidate();
            throw unavailable("list_streams", e);
        }
    }

    /**
     * Frames of {@code stream} from position {@code from} on, at most {@code maxFrames}.
     *
     * @throws UnknownStream if the ESGM has no such stream
     */
    public PullResult pull(String stream, long from, int maxFrames) throws EsgmUnavailableException, UnknownStream {
        try {
            return esgm().pull(stream, from, maxFrames);
        } catch (SystemException e) {
            invalidate();
            throw unavailable("pull of stream '" + stream + "' from position " + from, e);
        }
    }

    /** The ESGM's clock. */
    public long currentTime() throws EsgmUnavailableException {
        try {
            return esgm().current_time();
        } catch (SystemException e) {
            invalidate();
            throw unavailable("current_time", e);
        }
    }
}
