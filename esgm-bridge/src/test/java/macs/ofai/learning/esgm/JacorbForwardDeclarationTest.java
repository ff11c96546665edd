package macs.ofai.learning.esgm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;
import org.omg.CORBA.Any;
import org.omg.CORBA.ORB;
import org.omg.CORBA.TCKind;
import org.omg.CORBA.TypeCode;

import macs.ofai.esgm.EntityFrame;
import macs.ofai.esgm.EntityFrameHelper;
import macs.ofai.learning.data.types.ColorBlob;

/**
 * What JacORB makes of spec 4.1's forward declaration (recipes/jacorb.md), pinned so that the
 * README's warning stays true: the TypeCode of the sequence element is the forward-declared,
 * memberless AttributeValuePair, so an EntityFrame inside an {@code any} does not survive, which is
 * why esgm.idl never puts one there. Operations that carry frames directly marshal them through
 * the generated helpers and are exact (IiopPullTest, OmniOrbInteropTest).
 */
class JacorbForwardDeclarationTest {

    @Test
    void elementTypeCodeIsMemberlessAndAnAnyDoesNotSurvive() throws Exception {
        ORB orb = ORB.init(new String[0], EsgmOrbs.clientProperties(1000, 1000));
        try {
            TypeCode frame = EntityFrameHelper.type();
            assertEquals(2, frame.member_count());
            TypeCode seq = frame.member_type(1);
            while (seq.kind() == TCKind.tk_alias) {
                seq = seq.content_type();
            }
            TypeCode element = seq.content_type();
            assertEquals("IDL:esgm/AttributeValuePair:1.0", element.id());
            assertEquals(0, element.member_count(), "JacORB's TypeCode of the forward-declared element");

            Any any = orb.create_any();
            EntityFrame f = new DataStructureConverter().toFrame(new ColorBlob(1, 2, 3, 4, 5, 6));
            EntityFrameHelper.insert(any, f);
            org.omg.CORBA.portable.OutputStream out = orb.create_output_stream();
            out.write_any(any);
            assertThrows(RuntimeException.class,
                    () -> new DataStructureConverter().toValue(EntityFrameHelper.extract(out.create_input_stream().read_any())));
        } finally {
            orb.destroy();
        }
    }
}
